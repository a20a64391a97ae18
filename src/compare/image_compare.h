#pragma once
// Comparing two images: the figures (max and mean delta, differing pixels, PSNR, SSIM), the
// verdict against tolerances, and a difference image a person can read at a glance.
//
// Units: every delta and threshold is in 0..255 units, also for 16-bit images: a 16-bit delta
// of d levels counts as exactly d / 257 (one 16-bit level is 255 / 65535 = 1/257 = 0.00389...),
// so figures are fractional where a 16-bit image differs by other than a multiple of 257 levels,
// and integers, as before, for 8-bit images. 8-bit images are compared exactly; 16-bit images
// through Image16 without rounding.
// Channels: two images with the same channel count are compared as they are; with different
// counts both are first converted to RGBA (grey g -> (g, g, g), missing alpha opaque), and
// alpha counts as a channel like any other.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/png_io.h"
#include "text/bitmap_font.h"

namespace quatcam::compare {

/// Tolerances. A pixel "differs" when any channel differs by more than `threshold`. The
/// comparison passes when every criterion holds: differing pixels within max_differing_pixels
/// and within max_differing_fraction (when neither is given: no differing pixel at all),
/// mean_delta <= max_mean_delta (when given), ssim >= min_ssim (when given), and equal sizes.
struct CompareOptions {
  /// Per-channel delta (0..255 units, fractional allowed) still counted equal: a channel whose
  /// 16-bit delta is d levels differs when d / 257.0 > threshold.
  double threshold = 0.0;
  std::optional<long> max_differing_pixels;
  std::optional<double> max_differing_fraction;  ///< 0..1, share of all pixels
  std::optional<double> max_mean_delta;          ///< 0..255 units
  std::optional<double> min_ssim;                ///< -1..1; needs images of at least 11x11
  /// Do not count a differing pixel that is anti-aliasing (see is_antialiased below): it is
  /// reported in Comparison::antialiased_pixels instead of differing_pixels.
  bool ignore_antialiasing = false;
};

/// Whether the pixel (x, y), which differs between a and b beyond `threshold` (0..255 units),
/// looks like anti-aliasing that moved rather than a change: it lies on an edge in a or in b
/// (in that image one of its 8 neighbours differs from it by more than the threshold in some
/// channel), and the match holds both ways: a's pixel is within the threshold (every channel)
/// of one of b's 8 neighbours of (x, y), and b's pixel within it of one of a's. So an edge
/// shifted by one pixel is anti-aliasing, a pixel changed to a colour found in neither
/// neighbourhood is not. (In the spirit of pixelmatch's antialiased(), after Vysniauskas,
/// "Anti-aliased pixel and intensity slope detector", 2009, simplified to this stated rule.)
/// Neighbours outside the image do not exist. a and b must have the same size and channels.
/// Throws PreconditionError for images that differ in size or channels, (x, y) outside them or
/// a threshold outside 0..255 (or NaN).
bool is_antialiased(const image::Image16& a, const image::Image16& b, int x, int y, double threshold);

/// Throws InputError naming the option and its value unless threshold is 0..255,
/// max_differing_pixels >= 0, max_differing_fraction in [0, 1], max_mean_delta in [0, 255] and
/// min_ssim in [-1, 1] (NaN is refused everywhere). For checking options a user typed.
void validate(const CompareOptions& options);

/// The figures of one comparison. With size_mismatch, only width, height, expected_width,
/// expected_height and passed (false) mean anything; the other figures stay zero / empty.
struct Comparison {
  int width = 0;   ///< of the actual image
  int height = 0;  ///< of the actual image
  int expected_width = 0;
  int expected_height = 0;
  bool size_mismatch = false;
  double threshold = 0.0;  ///< the options' threshold the figures were counted with
  int channels = 0;  ///< channels compared: the common count, or 4 after converting to RGBA
  /// Largest per-channel difference in 0..255 units, exactly max_delta_16 / 257.0: an integer
  /// for 8-bit images, k / 257 for a 16-bit delta of k levels (1/257 for one level, 1 for 257),
  /// never 0 when the images differ, and max_delta > threshold exactly when
  /// differing_pixels > 0.
  double max_delta = 0.0;
  int max_delta_16 = 0;     ///< largest per-channel difference in 16-bit units (0..65535)
  double mean_delta = 0.0;  ///< mean |difference| over all channels of all pixels, 0..255 units
  long differing_pixels = 0;  ///< pixels with any channel delta > threshold (less those ignored)
  /// With ignore_antialiasing: differing pixels not counted because is_antialiased; else 0.
  /// max_delta, mean_delta, PSNR and SSIM still cover every pixel, so max_delta > threshold
  /// exactly when differing_pixels + antialiased_pixels > 0.
  long antialiased_pixels = 0;
  bool ignore_antialiasing = false;  ///< the options' ignore_antialiasing
  double differing_fraction = 0.0;  ///< differing_pixels / (width * height)
  /// 10 log10(255^2 / MSE), MSE over all channels of all pixels in 0..255 units; empty when
  /// the images are identical (MSE = 0, PSNR infinite).
  std::optional<double> psnr;
  /// Mean SSIM over luma (Rec. 601 0.299 R + 0.587 G + 0.114 B, alpha ignored), 0..255 units,
  /// Gaussian window 11x11 with sigma 1.5, K1 = 0.01, K2 = 0.03, averaged over the pixels whose
  /// window lies inside the image (Wang et al. 2004; equals scikit-image's structural_similarity
  /// with gaussian_weights=True, use_sample_covariance=False, data_range=255). Empty when
  /// either side is below 11 pixels.
  std::optional<double> ssim;
  bool passed = false;
};

/// Compares two 8-bit images (see the top of this file for units and channels) and judges
/// the figures against `options`. Throws PreconditionError for options validate() refuses or
/// an empty image, InputError when options.min_ssim is set and the images are too small for
/// SSIM. A size mismatch is a result (size_mismatch, not passed), not an exception.
Comparison compare(const image::Image& actual, const image::Image& expected, const CompareOptions& options);

/// As compare(const Image&, ...), for 16-bit images (or any mix, via to_image16).
Comparison compare(const image::Image16& actual, const image::Image16& expected, const CompareOptions& options);

/// A delta in 0..255 units as the line, the captions and the HTML report print it: an integer
/// as an integer ("3", never "3.0": every 8-bit figure), else six significant digits, more where
/// six would round the value down, so that the text given back as --threshold passes the same
/// image and a 16-bit level never reads as its neighbour or as an integer (one 16-bit level,
/// 1/257, reads "0.003891051"; 100 + 1/257 reads "100.004").
std::string delta_text(double delta);

/// A threshold as the line, the captions and the HTML report print it: the shortest text that
/// reads back as the same number ("8", "0.5", "0.0039"), so it shows what was given.
std::string threshold_text(double threshold);

/// SSIM as the line, the captions and the HTML report print it: six significant digits, more
/// when six would round a value below 1 up to "1" (the text never claims identity that is not
/// there).
std::string ssim_text(double ssim);

/// One readable line, e.g. "4x4: 1 of 16 pixels differ (6.25%) beyond threshold 0, max delta 3,
/// mean delta 0.0625, PSNR 55.40 dB, SSIM n/a (below 11x11): failed"; the threshold as
/// threshold_text, the max delta as delta_text, SSIM as ssim_text; PSNR reads "inf
/// (identical)" when empty. With ignore_antialiasing, ", N anti-aliased pixels ignored" follows
/// the threshold. A size mismatch reads "size mismatch: actual 8x6, expected 8x7: failed".
std::string to_string(const Comparison& comparison);

/// Prints to_string(comparison).
std::ostream& operator<<(std::ostream& out, const Comparison& comparison);

/// A difference image a person can read at a glance, 8-bit RGB. Where a pixel differs (any
/// channel delta > threshold) it is painted in a heat scale by its largest channel delta d:
/// from yellow (255, 255, 0) for a delta just above the threshold to red (255, 0, 0) for 255,
/// on a logarithmic scale (so a delta of 3 is as visible as one of 200). Every other pixel
/// shows the expected image dimmed to grey: luma composited over mid grey, mapped to
/// 32 + luma / 3 in all three channels, so unchanged pixels are always grey (R = G = B) and
/// never look like a difference. Size: that of the images; for a size mismatch the union
/// (max width x max height), pixels present on one side only in magenta (255, 0, 255).
/// With ignore_antialiasing, a differing pixel that is_antialiased is painted blue
/// (0, 128, 255) instead, so the ignored pixels can be seen.
/// The threshold is in 0..255 units, fractional allowed, and decides as in compare().
/// Throws PreconditionError for a threshold outside 0..255 (or NaN) or an empty image.
image::Image diff_image(const image::Image& actual, const image::Image& expected, double threshold,
                 bool ignore_antialiasing = false);

/// As diff_image(const Image&, ...), for 16-bit images (threshold still in 0..255 units).
image::Image diff_image(const image::Image16& actual, const image::Image16& expected, double threshold,
                 bool ignore_antialiasing = false);

/// The figures as short caption lines (upper case, for the built-in font of caption.h):
///   "PASSED" or "FAILED",
///   "DIFFERING 1 OF 16 PX (6.25%) > THRESHOLD 0" (+ ", 3 AA IGNORED" with ignore_antialiasing),
///   "MAX DELTA 3  MEAN 0.0625",
///   "PSNR 55.40 DB  SSIM N/A";
/// threshold, max delta and SSIM as threshold_text, delta_text and ssim_text;
/// for a size mismatch "FAILED" and "SIZE MISMATCH: ACTUAL 8X6, EXPECTED 8X7".
std::vector<std::string> caption_lines(const Comparison& comparison);

/// expected | actual | difference in one 8-bit RGB image: a label strip on top ("EXPECTED",
/// "ACTUAL", "DIFFERENCE"), then three panels, each max width x max height of the three
/// images, 4 pixels of kCaptionBackground between them and as padding where a picture is
/// smaller; expected and actual composited over mid grey (128) where they have alpha, grey
/// shown as grey; then, when `caption` is not empty, a caption strip (with_caption).
/// `difference` is typically diff_image(actual, expected, ...). Throws PreconditionError for an
/// empty image or a difference image that is not RGB.
image::Image side_by_side(const image::Image16& actual, const image::Image16& expected, const image::Image& difference,
                   const std::vector<std::string>& caption = {});

/// What `quatcam compare` does with two files: reads both with read_png16 (so 8- and 16-bit
/// files of any format compare in full precision), compares them under `options` and, when
/// diff_path is not empty, writes diff_image with a caption strip of caption_lines (with_caption)
/// to it with write_png (atomic) and `diff_text`; when side_by_side_path is not empty, writes
/// side_by_side with the same caption there (same text chunks).
/// Throws InputError for an unreadable or corrupt PNG (naming it) or bad options, Error when
/// an output image cannot be written.
Comparison compare_files(const std::filesystem::path& actual, const std::filesystem::path& expected,
                         const CompareOptions& options,
                         const std::filesystem::path& diff_path = {},
                         const std::vector<image::PngText>& diff_text = {},
                         const std::filesystem::path& side_by_side_path = {});

/// One file of a directory comparison: its path relative to both folders ('/'-separated).
struct FileComparison {
  std::string name;
  Comparison comparison;
};

/// A comparison of two folders: every PNG present in both, in name order, and the names of
/// those present on one side only. passed: every file passed and none is on one side only.
struct DirectoryComparison {
  std::vector<FileComparison> files;
  std::vector<std::string> only_in_actual;
  std::vector<std::string> only_in_expected;
  bool passed = false;
};

/// Compares every file whose name ends in ".png" (any case) found under both folders
/// (recursively, matched by relative path) with compare_files under `options`. For each file
/// that fails, when diff_dir (side_by_side_dir) is not empty, writes its captioned difference
/// (side-by-side) image to diff_dir / name (side_by_side_dir / name), creating folders.
/// Throws InputError when a folder does not exist or is not a folder, or for an unreadable PNG
/// in either (naming it); Error when an output cannot be written.
DirectoryComparison compare_directories(const std::filesystem::path& actual_dir,
                                        const std::filesystem::path& expected_dir,
                                        const CompareOptions& options,
                                        const std::filesystem::path& diff_dir = {},
                                        const std::filesystem::path& side_by_side_dir = {},
                                        const std::vector<image::PngText>& diff_text = {});

/// One summary line: "3 compared: 2 passed, 1 failed; 1 only in actual, 0 only in expected:
/// failed".
std::string summary(const DirectoryComparison& comparison);

}  // namespace quatcam::compare

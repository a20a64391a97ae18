#pragma once
// Comparing two images: the figures (max and mean delta, differing pixels, PSNR, SSIM), the
// verdict against tolerances, and a difference image a person can read at a glance.
//
// Units: every delta is in 0..255 units, also for 16-bit images (a 16-bit delta d counts as
// d / 257). 8-bit images are compared exactly; 16-bit images through Image16 without rounding.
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

namespace quatcam::image {

/// Tolerances. A pixel "differs" when any channel differs by more than `threshold`. The
/// comparison passes when every criterion holds: differing pixels within max_differing_pixels
/// and within max_differing_fraction (when neither is given: no differing pixel at all),
/// mean_delta <= max_mean_delta (when given), ssim >= min_ssim (when given), and equal sizes.
struct CompareOptions {
  int threshold = 0;  ///< per-channel delta (0..255) still counted equal
  std::optional<long> max_differing_pixels;
  std::optional<double> max_differing_fraction;  ///< 0..1, share of all pixels
  std::optional<double> max_mean_delta;          ///< 0..255 units
  std::optional<double> min_ssim;                ///< -1..1; needs images of at least 11x11
};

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
  int threshold = 0;  ///< the options' threshold the figures were counted with
  int channels = 0;  ///< channels compared: the common count, or 4 after converting to RGBA
  /// Largest per-channel difference in 0..255 units, rounded up: ceil(max_delta_16 / 257), so
  /// it is exact for 8-bit images, never 0 when the images differ, and
  /// max_delta > threshold exactly when differing_pixels > 0.
  int max_delta = 0;
  int max_delta_16 = 0;     ///< largest per-channel difference in 16-bit units (0..65535)
  double mean_delta = 0.0;  ///< mean |difference| over all channels of all pixels, 0..255 units
  long differing_pixels = 0;        ///< pixels with any channel delta > threshold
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
Comparison compare(const Image& actual, const Image& expected, const CompareOptions& options);

/// As compare(const Image&, ...), for 16-bit images (or any mix, via to_image16).
Comparison compare(const Image16& actual, const Image16& expected, const CompareOptions& options);

/// One readable line, e.g. "4x4: 1 of 16 pixels differ (6.25%) beyond threshold 0, max delta 3,
/// mean delta 0.0625, PSNR 55.40 dB, SSIM n/a (below 11x11): failed"; PSNR reads "inf
/// (identical)" when empty; SSIM has six significant digits, more when six would round a value
/// below 1 up to "1". A size mismatch reads "size mismatch: actual 8x6, expected 8x7: failed".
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
/// Throws PreconditionError for a threshold outside 0..255 or an empty image.
Image diff_image(const Image& actual, const Image& expected, int threshold);

/// As diff_image(const Image&, ...), for 16-bit images (threshold still in 0..255 units).
Image diff_image(const Image16& actual, const Image16& expected, int threshold);

/// What `quatcam compare` does with two files: reads both with read_png16 (so 8- and 16-bit
/// files of any format compare in full precision), compares them under `options` and, when
/// diff_path is not empty, writes diff_image to it with write_png (atomic) and `diff_text`.
/// Throws InputError for an unreadable or corrupt PNG (naming it) or bad options, Error when
/// the diff cannot be written.
Comparison compare_files(const std::filesystem::path& actual, const std::filesystem::path& expected,
                         const CompareOptions& options,
                         const std::filesystem::path& diff_path = {},
                         const std::vector<PngText>& diff_text = {});

}  // namespace quatcam::image

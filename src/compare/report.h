#pragma once
// The HTML report of `quatcam compare ... --report DIR`: every comparison of a run as
// thumbnails (expected, actual, difference) with its figures, failures first.
//
// The folder holds index.html and, per comparison, three PNG thumbnails and the three images
// at full size (each thumbnail links to its full-size image), named by the row's position in
// the report (thumbnail_name, full_size_name), never by the compared file's name, so any name
// is safe. The folder is self-contained: index.html has inline CSS, no script, no external
// link; it refers only to the images beside it, so the folder can be moved or archived whole.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "compare/image_compare.h"

namespace quatcam::compare {

/// Largest width in pixels of a thumbnail (downscale_box).
inline constexpr int kThumbnailMaxWidth = 256;

/// One row of the report: the name shown (escaped in the HTML), the two compared PNG files
/// (read again for the thumbnails) and the figures compare_files gave for them.
struct ReportEntry {
  std::string name;
  std::filesystem::path actual;
  std::filesystem::path expected;
  Comparison comparison;
};

/// A run: its rows in any order, the files present on one side only (folder mode), and a title
/// (shown escaped, e.g. "quatcam compare out against golden").
struct Report {
  std::string title;
  std::vector<ReportEntry> entries;
  std::vector<std::string> only_in_actual;
  std::vector<std::string> only_in_expected;
};

/// The rows in report order: failures first, then passes, each group sorted by name (byte
/// order); equal names keep their given order.
std::vector<ReportEntry> report_order(std::vector<ReportEntry> entries);

/// `text` with & < > " ' replaced by &amp; &lt; &gt; &quot; &#39;, safe in element text and in
/// quoted attribute values.
std::string html_escape(std::string_view text);

/// Kinds of thumbnail, in the order the report shows them.
enum class Thumbnail { expected, actual, difference };

/// File name of a thumbnail of the row at `index` (0-based, in report order):
/// "NNNN-expected.png", "NNNN-actual.png" or "NNNN-diff.png", NNNN = index + 1 with at least
/// four digits.
std::string thumbnail_name(std::size_t index, Thumbnail kind);

/// File name of the full-size image a thumbnail links to: "NNNN-expected-full.png",
/// "NNNN-actual-full.png" or "NNNN-diff-full.png" (NNNN as in thumbnail_name).
std::string full_size_name(std::size_t index, Thumbnail kind);

/// index.html for `report`: the title; a summary line "N compared, F failed, P passed; A only in
/// actual, E only in expected" followed by those names; then one row per entry in report_order,
/// each with its name, PASSED or FAILED, the three thumbnails (thumbnail_name of its position,
/// alt text "expected", "actual", "difference"), each a link to its full_size_name, and its
/// figures: size, max delta (delta_text: fractional for 16-bit deltas), mean delta,
/// differing pixels with the fraction and the threshold (threshold_text), PSNR ("inf
/// (identical)" when empty), SSIM (ssim_text; "n/a" when empty), anti-aliased pixels ignored (with ignore_antialiasing) — or, for a
/// size mismatch, both sizes. Every name and the title are html_escape'd. Deterministic: the
/// same report gives the same bytes. Never throws but for allocation.
std::string report_html(const Report& report);

/// Writes the report into `dir` (which must exist): for each entry in report_order, reads its
/// two PNGs (read_png16), and writes the thumbnails of expected, actual and diff_image (with the
/// comparison's threshold and ignore_antialiasing) as 8-bit PNGs shrunk by downscale_box to at
/// most kThumbnailMaxWidth wide, and the full-size images: byte copies of the two compared
/// files and the difference image as an 8-bit PNG; then index.html (report_html) last, so it
/// only appears once every image it shows is there. Every file is written atomically (write_png,
/// write_file_atomic). Throws InputError for an unreadable PNG, Error when a file cannot be
/// written (naming it).
void write_report(const std::filesystem::path& dir, const Report& report);

}  // namespace quatcam::compare

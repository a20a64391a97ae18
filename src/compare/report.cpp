#include "compare/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <utility>

#include "base/atomic_file.h"
#include "base/error.h"
#include "image/downscale.h"
#include "image/png_io.h"

namespace quatcam::compare {
namespace {

// Inline, so index.html needs nothing beside its thumbnails. Failed rows get a red rule.
constexpr std::string_view kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222;background:#fafafa}
h1{font-size:1.3em}
.summary{font-size:1.1em;font-weight:bold}
table.report{border-collapse:collapse}
table.report>tbody>tr>td,table.report>thead>tr>th{border-top:1px solid #ccc;padding:6px 8px;vertical-align:top;text-align:left}
tr.failed>td:first-child{border-left:6px solid #c62828}
tr.passed>td:first-child{border-left:6px solid #2e7d32}
.verdict-failed{color:#c62828;font-weight:bold}
.verdict-passed{color:#2e7d32;font-weight:bold}
.name{font-family:monospace;word-break:break-all;max-width:20em}
img{max-width:256px;image-rendering:pixelated;background:#808080;display:block}
ul.figures{margin:0;padding-left:1.1em;font-size:.9em}
)";

bool by_verdict_then_name(const ReportEntry& a, const ReportEntry& b) {
  if (a.comparison.passed != b.comparison.passed) return !a.comparison.passed;
  return a.name < b.name;
}

void append_figures(std::string& html, const Comparison& c) {
  html += "<ul class=\"figures\">";
  const auto item = [&html](std::string_view label, const std::string& value) {
    html += fmt::format("<li>{}: {}</li>", label, value);
  };
  if (c.size_mismatch) {
    item("size mismatch", fmt::format("actual {}x{}, expected {}x{}", c.width, c.height,
                                      c.expected_width, c.expected_height));
  } else {
    const long total = long{c.width} * long{c.height};
    item("size", fmt::format("{}x{}", c.width, c.height));
    item("max delta", delta_text(c.max_delta));
    item("mean delta", fmt::format("{:.4g}", c.mean_delta));
    item("differing pixels", fmt::format("{} of {} ({:.4g}%) beyond threshold {}",
                                         c.differing_pixels, total,
                                         100.0 * c.differing_fraction,
                                         threshold_text(c.threshold)));
    item("PSNR", c.psnr ? fmt::format("{:.2f} dB", *c.psnr) : std::string("inf (identical)"));
    item("SSIM", c.ssim ? ssim_text(*c.ssim) : std::string("n/a (below 11x11)"));
    if (c.ignore_antialiasing)
      item("anti-aliased pixels ignored", fmt::format("{}", c.antialiased_pixels));
  }
  html += "</ul>";
}

void append_one_side(std::string& html, std::string_view side,
                     const std::vector<std::string>& names) {
  if (names.empty()) return;
  html += fmt::format("<p>Only in {}:</p>\n<ul class=\"one-side\">\n", side);
  for (const std::string& name : names)
    html += fmt::format("<li class=\"name\">{}</li>\n", html_escape(name));
  html += "</ul>\n";
}

const char* kind_name(Thumbnail kind) {
  return kind == Thumbnail::expected ? "expected" : kind == Thumbnail::actual ? "actual" : "diff";
}

// The compared file's bytes at `to`, written atomically: the full-size image is what was
// compared, whatever its bit depth or colour type.
void copy_file_atomic(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ifstream in(from, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in || !bytes) throw InputError(fmt::format("cannot read '{}' for the report", from.string()));
  base::write_file_atomic(to, bytes.str());
}

}  // namespace

std::vector<ReportEntry> report_order(std::vector<ReportEntry> entries) {
  std::stable_sort(entries.begin(), entries.end(), by_verdict_then_name);
  return entries;
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string thumbnail_name(std::size_t index, Thumbnail kind) {
  return fmt::format("{:04}-{}.png", index + 1, kind_name(kind));
}

std::string full_size_name(std::size_t index, Thumbnail kind) {
  return fmt::format("{:04}-{}-full.png", index + 1, kind_name(kind));
}

std::string report_html(const Report& report) {
  const std::vector<ReportEntry> entries = report_order(report.entries);
  const auto failed = std::count_if(entries.begin(), entries.end(),
                                    [](const ReportEntry& e) { return !e.comparison.passed; });
  const std::string title = html_escape(report.title);
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += fmt::format("<title>{}</title>\n<style>\n{}</style>\n</head>\n<body>\n", title, kStyle);
  html += fmt::format("<h1>{}</h1>\n", title);
  html += fmt::format(
      "<p class=\"summary\">{} compared, {} failed, {} passed; {} only in actual, {} only in "
      "expected</p>\n",
      entries.size(), failed, static_cast<long>(entries.size()) - failed,
      report.only_in_actual.size(), report.only_in_expected.size());
  append_one_side(html, "actual", report.only_in_actual);
  append_one_side(html, "expected", report.only_in_expected);
  html += "<table class=\"report\">\n<thead><tr><th>file</th><th>expected</th><th>actual</th>"
          "<th>difference</th><th>figures</th></tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ReportEntry& e = entries[i];
    const char* verdict = e.comparison.passed ? "passed" : "failed";
    html += fmt::format("<tr class=\"{}\"><td><div class=\"name\">{}</div>"
                        "<div class=\"verdict-{}\">{}</div></td>",
                        verdict, html_escape(e.name), verdict,
                        e.comparison.passed ? "PASSED" : "FAILED");
    for (const auto& [kind, alt] : {std::pair{Thumbnail::expected, "expected"},
                                    std::pair{Thumbnail::actual, "actual"},
                                    std::pair{Thumbnail::difference, "difference"}})
      html += fmt::format("<td><a href=\"{}\"><img src=\"{}\" alt=\"{}\"></a></td>",
                          full_size_name(i, kind), thumbnail_name(i, kind), alt);
    html += "<td>";
    append_figures(html, e.comparison);
    html += "</td></tr>\n";
  }
  html += "</tbody>\n</table>\n</body>\n</html>\n";
  return html;
}

void write_report(const std::filesystem::path& dir, const Report& report) {
  const std::vector<ReportEntry> entries = report_order(report.entries);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ReportEntry& e = entries[i];
    const image::Image16 actual = image::read_png16(e.actual);
    const image::Image16 expected = image::read_png16(e.expected);
    const image::Image diff = diff_image(actual, expected, e.comparison.threshold,
                                  e.comparison.ignore_antialiasing);
    image::write_png(dir / thumbnail_name(i, Thumbnail::expected),
              image::downscale_box(image::to_image8(expected), kThumbnailMaxWidth));
    image::write_png(dir / thumbnail_name(i, Thumbnail::actual),
              image::downscale_box(image::to_image8(actual), kThumbnailMaxWidth));
    image::write_png(dir / thumbnail_name(i, Thumbnail::difference),
              image::downscale_box(diff, kThumbnailMaxWidth));
    copy_file_atomic(e.expected, dir / full_size_name(i, Thumbnail::expected));
    copy_file_atomic(e.actual, dir / full_size_name(i, Thumbnail::actual));
    image::write_png(dir / full_size_name(i, Thumbnail::difference), diff);
  }
  base::write_file_atomic(dir / "index.html", report_html(report));
}

}  // namespace quatcam::compare

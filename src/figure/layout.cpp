#include "figure/layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/error.h"

namespace quatcam::figure {
namespace {

constexpr double kLineHeightEm = 1.3;    // caption line spacing
constexpr double kCaptionGapEm = 0.5;    // view to first caption line
constexpr double kTitleStripEm = 1.6;    // title strip height
constexpr int kMinMarginPx = 16;

int ceil_px(double x) { return static_cast<int>(std::ceil(x - 1e-9)); }

}  // namespace

std::vector<std::string> wrap_text(const text::Font& font, const std::string& text, double size_px, double max_width_px) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& w : words) {
    const std::string candidate = line.empty() ? w : line + " " + w;
    if (!line.empty() && text::measure_markup(font, candidate, size_px).width_px > max_width_px) {
      lines.push_back(line);
      line = w;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

FigureLayout layout_figure(const text::Font& font, const std::vector<std::pair<int, int>>& view_sizes,
                           const std::vector<std::string>& captions, const FigureStyle& style) {
  if (view_sizes.empty() || view_sizes.size() != captions.size() || style.columns < 1 || style.gap_px < 0) {
    throw PreconditionError("layout_figure", fmt::format("{} views, {} captions, {} columns, gap {}", view_sizes.size(),
                                                         captions.size(), style.columns, style.gap_px));
  }
  const std::size_t n = view_sizes.size();
  const std::size_t cols = std::min<std::size_t>(static_cast<std::size_t>(style.columns), n);
  const std::size_t rows = (n + cols - 1) / cols;
  std::vector<int> col_width(cols, 0), row_height(rows, 0);
  for (std::size_t i = 0; i < n; ++i) col_width[i % cols] = std::max(col_width[i % cols], view_sizes[i].first);
  FigureLayout layout;
  layout.cells.resize(n);
  const double line_px = kLineHeightEm * style.caption_size_px;
  std::vector<int> caption_height(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    layout.cells[i].caption_lines = wrap_text(font, captions[i], style.caption_size_px, col_width[i % cols]);
    const std::size_t lines = layout.cells[i].caption_lines.size();
    caption_height[i] = lines == 0 ? 0 : ceil_px(kCaptionGapEm * style.caption_size_px + static_cast<double>(lines) * line_px);
    row_height[i / cols] = std::max(row_height[i / cols], view_sizes[i].second + caption_height[i]);
  }
  const int margin = std::max(style.gap_px, kMinMarginPx);
  const int title_h = style.title.empty() ? 0 : ceil_px(kTitleStripEm * style.title_size_px);
  int width = 2 * margin + static_cast<int>(cols - 1) * style.gap_px;
  for (int w : col_width) width += w;
  if (!style.title.empty()) {
    width = std::max(width, 2 * margin + ceil_px(text::measure_markup(font, style.title, style.title_size_px).width_px));
  }
  int height = 2 * margin + title_h + static_cast<int>(rows - 1) * style.gap_px;
  for (int h : row_height) height += h;
  layout.width = width;
  layout.height = height;
  // The grid is centred horizontally (the title may be wider).
  int grid_w = static_cast<int>(cols - 1) * style.gap_px;
  for (int w : col_width) grid_w += w;
  const int x0 = (width - grid_w) / 2;
  // The title's baseline: its strip is 1.6 em; the box (ascent 0.93 em, descent 0.24 em)
  // centred in it puts the baseline at 0.8 + 0.35 em.
  if (!style.title.empty()) {
    const text::TextBox box = text::measure_markup(font, style.title, style.title_size_px);
    layout.title_baseline = margin + 0.5 * (title_h + box.ascent_px - box.descent_px);
  }
  int y = margin + title_h;
  for (std::size_t r = 0; r < rows; ++r) {
    int x = x0;
    for (std::size_t c = 0; c < cols; ++c) {
      const std::size_t i = r * cols + c;
      if (i < n) {
        FigureLayout::Cell& cell = layout.cells[i];
        cell.x = x;
        cell.y = y;
        cell.width = col_width[c];
        cell.height = row_height[r];
        cell.view_x = x + (col_width[c] - view_sizes[i].first) / 2;
        cell.view_y = y;
        const double first = y + view_sizes[i].second + kCaptionGapEm * style.caption_size_px;
        for (std::size_t k = 0; k < cell.caption_lines.size(); ++k) {
          // Baseline at 0.93 em (DejaVu's ascender) into each line's box, rounded to a pixel.
          cell.caption_baselines.push_back(std::round(first + static_cast<double>(k) * line_px + 0.93 * style.caption_size_px));
        }
      }
      x += col_width[c] + style.gap_px;
    }
    y += row_height[r] + style.gap_px;
  }
  return layout;
}

image::Image compose_figure(const text::Font& font, const std::vector<image::Image>& views, const std::vector<std::string>& captions,
                     const FigureStyle& style) {
  std::vector<std::pair<int, int>> sizes;
  for (const image::Image& v : views) {
    if (v.channels != 3 && v.channels != 4) {
      throw PreconditionError("compose_figure", fmt::format("a view has {} channels; expected 3 or 4", v.channels));
    }
    sizes.emplace_back(v.width, v.height);
  }
  const FigureLayout layout = layout_figure(font, sizes, captions, style);
  image::Image out(layout.width, layout.height, 3);
  for (std::size_t i = 0; i < out.pixels.size(); i += 3) {
    out.pixels[i] = style.background[0];
    out.pixels[i + 1] = style.background[1];
    out.pixels[i + 2] = style.background[2];
  }
  text::TextStyle text;
  text.color = style.text_color;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const image::Image& v = views[i];
    const FigureLayout::Cell& cell = layout.cells[i];
    for (int y = 0; y < v.height; ++y) {
      const std::uint8_t* src = v.row(y);
      std::uint8_t* dst = out.row(cell.view_y + y) + static_cast<std::size_t>(cell.view_x) * 3;
      for (int x = 0; x < v.width; ++x) {
        for (int c = 0; c < 3; ++c) {
          const int s = src[x * v.channels + c];
          if (v.channels == 4) {
            const int a = src[x * 4 + 3];
            dst[x * 3 + c] = static_cast<std::uint8_t>((s * a + style.background[static_cast<std::size_t>(c)] * (255 - a) + 127) / 255);
          } else {
            dst[x * 3 + c] = static_cast<std::uint8_t>(s);
          }
        }
      }
    }
    text.size_px = style.caption_size_px;
    for (std::size_t k = 0; k < cell.caption_lines.size(); ++k) {
      const double w = text::measure_markup(font, cell.caption_lines[k], style.caption_size_px).width_px;
      text::draw_markup(out, font, cell.caption_lines[k], std::round(cell.x + 0.5 * (cell.width - w)), cell.caption_baselines[k], text);
    }
  }
  if (!style.title.empty()) {
    text.size_px = style.title_size_px;
    const double w = text::measure_markup(font, style.title, style.title_size_px).width_px;
    text::draw_markup(out, font, style.title, std::round(0.5 * (layout.width - w)), layout.title_baseline, text);
  }
  return out;
}

}  // namespace quatcam::figure

#pragma once
// Composition of a figure: views (rendered images) in a grid with a caption under each and a
// title above, on a plain background, text drawn with FreeType (text/font.h).
//
// Geometry (pixels, x right, y down):
//   margin = gap (at least 16 px) around everything; the title strip (when there is a title)
//   is 1.6 title_size high; cells are placed row by row, `columns` per row, gap apart. A
//   column is as wide as its widest view, a row as high as its tallest view plus its tallest
//   caption. A view sits centred at the top of its cell; its caption, wrapped at spaces to the
//   cell width, below it, each line 1.3 caption_size high, centred, 0.5 caption_size below the
//   view.

#include <string>
#include <vector>

#include "image/image.h"
#include "text/bitmap_font.h"  // Rgb
#include "text/font.h"

namespace quatcam::figure {

struct FigureStyle {
  int columns = 2;            ///< >= 1
  int gap_px = 24;            ///< >= 0
  double caption_size_px = 20.0;
  double title_size_px = 28.0;
  std::string title;          ///< empty: no title strip
  image::Rgb background{255, 255, 255};
  image::Rgb text_color{20, 20, 20};
};

/// Where everything goes: computed from the view sizes and the captions' widths.
struct FigureLayout {
  struct Cell {
    int x = 0, y = 0;            ///< top-left of the cell
    int width = 0, height = 0;   ///< the cell (column width x row height)
    int view_x = 0, view_y = 0;  ///< top-left of the view
    std::vector<std::string> caption_lines;
    std::vector<double> caption_baselines;  ///< y of each line's baseline
  };
  int width = 0, height = 0;
  double title_baseline = 0.0;  ///< y of the title's baseline (no title: unused)
  std::vector<Cell> cells;      ///< one per view, in order
};

/// Greedy word wrap of markup `text` at spaces to at most max_width_px per line (a word wider
/// than that gets a line of its own). Empty text: no lines.
std::vector<std::string> wrap_text(const text::Font& font, const std::string& text, double size_px, double max_width_px);

/// The layout of views of `view_sizes` (width, height each) with `captions` (one per view).
/// Throws PreconditionError when the counts differ, there are no views, columns < 1 or
/// gap < 0; InputError for caption or title markup that text/font.h refuses.
FigureLayout layout_figure(const text::Font& font, const std::vector<std::pair<int, int>>& view_sizes,
                           const std::vector<std::string>& captions, const FigureStyle& style);

/// The composed figure, 8-bit RGB: background, views copied in (RGBA views composited over the
/// background), captions and title drawn in text_color. Throws as layout_figure, and
/// PreconditionError for a view of other than 3 or 4 channels.
image::Image compose_figure(const text::Font& font, const std::vector<image::Image>& views, const std::vector<std::string>& captions,
                     const FigureStyle& style);

}  // namespace quatcam::figure

#include "text/bitmap_font.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

#include "base/error.h"

namespace quatcam::text {
namespace {

// One glyph: 7 rows of 5 columns, top row first, '#' lit and '.' dark (35 characters).
struct Glyph {
  char character;
  const char* rows;
};

// A classic 5x7 dot-matrix font, drawn here so that quatcam needs no font library.
constexpr Glyph kFont[] = {
    {' ', "....." "....." "....." "....." "....." "....." "....."},
    {'0', ".###." "#...#" "#..##" "#.#.#" "##..#" "#...#" ".###."},
    {'1', "..#.." ".##.." "..#.." "..#.." "..#.." "..#.." ".###."},
    {'2', ".###." "#...#" "....#" "...#." "..#.." ".#..." "#####"},
    {'3', "#####" "...#." "..#.." "...#." "....#" "#...#" ".###."},
    {'4', "...#." "..##." ".#.#." "#..#." "#####" "...#." "...#."},
    {'5', "#####" "#...." "####." "....#" "....#" "#...#" ".###."},
    {'6', "..##." ".#..." "#...." "####." "#...#" "#...#" ".###."},
    {'7', "#####" "....#" "...#." "..#.." ".#..." ".#..." ".#..."},
    {'8', ".###." "#...#" "#...#" ".###." "#...#" "#...#" ".###."},
    {'9', ".###." "#...#" "#...#" ".####" "....#" "...#." ".##.."},
    {'A', ".###." "#...#" "#...#" "#####" "#...#" "#...#" "#...#"},
    {'B', "####." "#...#" "#...#" "####." "#...#" "#...#" "####."},
    {'C', ".###." "#...#" "#...." "#...." "#...." "#...#" ".###."},
    {'D', "###.." "#..#." "#...#" "#...#" "#...#" "#..#." "###.."},
    {'E', "#####" "#...." "#...." "####." "#...." "#...." "#####"},
    {'F', "#####" "#...." "#...." "####." "#...." "#...." "#...."},
    {'G', ".###." "#...#" "#...." "#.###" "#...#" "#...#" ".####"},
    {'H', "#...#" "#...#" "#...#" "#####" "#...#" "#...#" "#...#"},
    {'I', ".###." "..#.." "..#.." "..#.." "..#.." "..#.." ".###."},
    {'J', "..###" "...#." "...#." "...#." "...#." "#..#." ".##.."},
    {'K', "#...#" "#..#." "#.#.." "##..." "#.#.." "#..#." "#...#"},
    {'L', "#...." "#...." "#...." "#...." "#...." "#...." "#####"},
    {'M', "#...#" "##.##" "#.#.#" "#.#.#" "#...#" "#...#" "#...#"},
    {'N', "#...#" "#...#" "##..#" "#.#.#" "#..##" "#...#" "#...#"},
    {'O', ".###." "#...#" "#...#" "#...#" "#...#" "#...#" ".###."},
    {'P', "####." "#...#" "#...#" "####." "#...." "#...." "#...."},
    {'Q', ".###." "#...#" "#...#" "#...#" "#.#.#" "#..#." ".##.#"},
    {'R', "####." "#...#" "#...#" "####." "#.#.." "#..#." "#...#"},
    {'S', ".####" "#...." "#...." ".###." "....#" "....#" "####."},
    {'T', "#####" "..#.." "..#.." "..#.." "..#.." "..#.." "..#.."},
    {'U', "#...#" "#...#" "#...#" "#...#" "#...#" "#...#" ".###."},
    {'V', "#...#" "#...#" "#...#" "#...#" "#...#" ".#.#." "..#.."},
    {'W', "#...#" "#...#" "#...#" "#.#.#" "#.#.#" "#.#.#" ".#.#."},
    {'X', "#...#" "#...#" ".#.#." "..#.." ".#.#." "#...#" "#...#"},
    {'Y', "#...#" "#...#" ".#.#." "..#.." "..#.." "..#.." "..#.."},
    {'Z', "#####" "....#" "...#." "..#.." ".#..." "#...." "#####"},
    {'.', "....." "....." "....." "....." "....." ".##.." ".##.."},
    {',', "....." "....." "....." "....." ".##.." "..#.." ".#..."},
    {':', "....." ".##.." ".##.." "....." ".##.." ".##.." "....."},
    {';', "....." ".##.." ".##.." "....." ".##.." "..#.." ".#..."},
    {'%', "##..." "##..#" "...#." "..#.." ".#..." "#..##" "...##"},
    {'(', "...#." "..#.." ".#..." ".#..." ".#..." "..#.." "...#."},
    {')', ".#..." "..#.." "...#." "...#." "...#." "..#.." ".#..."},
    {'[', ".###." ".#..." ".#..." ".#..." ".#..." ".#..." ".###."},
    {']', ".###." "...#." "...#." "...#." "...#." "...#." ".###."},
    {'-', "....." "....." "....." "#####" "....." "....." "....."},
    {'+', "....." "..#.." "..#.." "#####" "..#.." "..#.." "....."},
    {'/', "....." "....#" "...#." "..#.." ".#..." "#...." "....."},
    {'=', "....." "....." "#####" "....." "#####" "....." "....."},
    {'<', "...#." "..#.." ".#..." "#...." ".#..." "..#.." "...#."},
    {'>', ".#..." "..#.." "...#." "....#" "...#." "..#.." ".#..."},
    {'_', "....." "....." "....." "....." "....." "....." "#####"},
    {'|', "..#.." "..#.." "..#.." "..#.." "..#.." "..#.." "..#.."},
    {'\'', "..#.." "..#.." ".#..." "....." "....." "....." "....."},
    {'!', "..#.." "..#.." "..#.." "..#.." "..#.." "....." "..#.."},
    {'?', ".###." "#...#" "....#" "...#." "..#.." "....." "..#.."},
};

const char* glyph_rows(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  for (const Glyph& glyph : kFont)
    if (glyph.character == c) return glyph.rows;
  return glyph_rows('?');
}

void check_rgb(const char* function, const image::Image& image) {
  if (image.channels != 3 || image.width < 1 || image.height < 1)
    throw PreconditionError(function, fmt::format("image {}x{}x{} must be non-empty RGB",
                                                  image.width, image.height, image.channels));
}

}  // namespace

int text_width(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return static_cast<int>(text.size()) * kGlyphAdvance * scale - scale;
}

void draw_text(image::Image& image, int x, int y, std::string_view text, int scale, const image::Rgb& colour) {
  check_rgb("draw_text", image);
  if (scale < 1) throw PreconditionError("draw_text", fmt::format("scale {} must be >= 1", scale));
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char* rows = glyph_rows(text[i]);
    const int left = x + static_cast<int>(i) * kGlyphAdvance * scale;
    for (int gy = 0; gy < kGlyphHeight; ++gy) {
      for (int gx = 0; gx < kGlyphWidth; ++gx) {
        if (rows[gy * kGlyphWidth + gx] != '#') continue;
        for (int py = y + gy * scale; py < y + (gy + 1) * scale; ++py) {
          if (py < 0 || py >= image.height) continue;
          std::uint8_t* row = image.row(py);
          for (int px = left + gx * scale; px < left + (gx + 1) * scale; ++px) {
            if (px < 0 || px >= image.width) continue;
            std::copy(colour.begin(), colour.end(), row + static_cast<std::size_t>(px) * 3);
          }
        }
      }
    }
  }
}

int caption_scale(int width) { return width >= 640 ? 2 : 1; }

image::Image with_caption(const image::Image& image, const std::vector<std::string>& lines) {
  check_rgb("with_caption", image);
  if (lines.empty()) return image;
  const int scale = caption_scale(image.width);
  int text_w = 0;
  for (const std::string& line : lines) text_w = std::max(text_w, text_width(line, scale));
  const int width = std::max(image.width, text_w + 2 * kCaptionMargin);
  const int strip =
      2 * kCaptionMargin + (static_cast<int>(lines.size()) * kLineAdvance - 2) * scale;
  image::Image out(width, image.height + strip, 3);
  for (int y = 0; y < out.height; ++y) {
    std::uint8_t* row = out.row(y);
    for (int x = 0; x < out.width; ++x)
      std::copy(kCaptionBackground.begin(), kCaptionBackground.end(),
                row + static_cast<std::size_t>(x) * 3);
    if (y < image.height) std::copy(image.row(y), image.row(y) + image.row_samples(), row);
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    draw_text(out, kCaptionMargin,
              image.height + kCaptionMargin + static_cast<int>(i) * kLineAdvance * scale,
              lines[i], scale, kCaptionText);
  return out;
}

}  // namespace quatcam::text

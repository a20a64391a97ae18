#pragma once
// Anti-aliased text on 8-bit images through FreeType, for labels in figures: UTF-8 text with a
// tiny sub/superscript markup, any size in pixels, a colour and an outline (halo) so it reads
// on any background. FreeType itself stays inside text.cpp.
//
// Markup (the whole of it):
//   `v_rot`, `v_{rot}`   "rot" as a subscript of "v"
//   `x^2`, `q^{-1}`      "2", "-1" as a superscript
//   `\_ \^ \{ \} \\`     a literal _ ^ { } backslash
// After `_` or `^` comes either `{...}` (plain text up to the matching `}`: no nesting, no `_`
// or `^` inside, escapes allowed) or a run of letters and digits (ASCII letters and digits,
// Latin-1 and Latin Extended-A/B letters, Greek letters U+0370..U+03FF), e.g. `ω_x2` -> ω with
// subscript "x2", `θ_1 + θ_2` -> two subscripts. Anything else (a `_` before a space, `-` or the
// end, a bare `{` or `}`, a backslash before another character, malformed UTF-8) is an error:
// InputError with a message naming the character offset. Sub/superscripts are set at 0.7 of the
// size, their baseline 0.2 em below / 0.38 em above the main baseline.
//
// Layout: one line, left to right, glyph by glyph (no kerning, no shaping: Latin, Greek and
// symbols are fine; Arabic or Indic scripts are not shaped). Unhinted outlines at fractional
// pen positions, so the text at size 2s is the text at size s at twice the resolution.
// Compositing is in the image's 8-bit encoded values (sRGB for renders), as is usual for text:
// the outline (the glyphs grown by outline_px, FT_Stroker) is laid over the image first, then
// the glyph fill over it, each with coverage x opacity, "over" with straight alpha (see
// draw_markup).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.h"
#include "text/bitmap_font.h"  // Rgb

namespace quatcam::text {

/// The font labels use, from Debian's fonts-dejavu-core.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
/// Size of sub- and superscripts relative to the text's size.
inline constexpr double kScriptScale = 0.7;
/// Baseline drop of a subscript and rise of a superscript, in ems of the text's size.
inline constexpr double kSubscriptDropEm = 0.2;
inline constexpr double kSuperscriptRiseEm = 0.38;

/// One run of parsed markup: its code points and where it sits.
struct TextRun {
  enum class Shift { none, subscript, superscript };
  std::u32string text;
  Shift shift = Shift::none;

  friend bool operator==(const TextRun&, const TextRun&) = default;
};

/// Parses the markup above into runs (adjacent plain text forms one run; empty runs are
/// dropped). Throws InputError (no file location: callers with one catch and rethrow) for
/// malformed UTF-8 or markup, naming the byte offset and what was expected.
std::vector<TextRun> parse_markup(std::string_view utf8);

/// Layout box of one line of text relative to its pen origin on the baseline (x right, y DOWN,
/// in pixels): it spans x in [0, width_px] and y in [-ascent_px, descent_px]. Its height is the
/// font's ascender to descender at the size (DejaVu Sans: 0.928 em and 0.236 em), extended to
/// cover raised and lowered runs; width is the sum of the unhinted advances.
struct TextBox {
  double width_px = 0.0;
  double ascent_px = 0.0;
  double descent_px = 0.0;
};

/// How draw_markup draws: size of the em square in pixels (> 0), fill and outline colour
/// (8-bit values as the image holds them), outline width in pixels (>= 0, 0 none) and an
/// opacity in [0, 1] that multiplies both.
struct TextStyle {
  double size_px = 16.0;
  image::Rgb color{0, 0, 0};
  double outline_px = 0.0;
  image::Rgb outline_color{255, 255, 255};
  double opacity = 1.0;
};

namespace detail {
struct FontFace;  // FreeType library, face and stroker (text.cpp)
}  // namespace detail

/// A FreeType face loaded from a font file. Move-only; not thread-safe (one per thread).
class Font {
 public:
  /// Loads the font; throws quatcam::Error naming the path when it cannot be opened or is no
  /// font, and, for kDefaultFontPath, the Debian package that provides it (fonts-dejavu-core).
  explicit Font(const std::filesystem::path& path = kDefaultFontPath);
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Whether the font has a glyph for `code_point` (else it would draw the .notdef box).
  bool has_glyph(char32_t code_point) const;
  const std::filesystem::path& path() const;

 private:
  friend TextBox measure_markup(const Font& font, std::string_view markup, double size_px);
  friend void draw_markup(image::Image& image, const Font& font, std::string_view markup, double x,
                          double y, const TextStyle& style);
  std::unique_ptr<detail::FontFace> impl_;  // the face's size is scratch state, set per run
};

/// The default font (kDefaultFontPath), loaded on first use and kept for the process (one per
/// thread). Throws as Font(kDefaultFontPath) does.
Font& default_font();

/// The layout box of `markup` at size_px (see TextBox). Throws as parse_markup does, InputError
/// naming the character (U+XXXX) when the font has no glyph for it, PreconditionError unless
/// size_px > 0.
TextBox measure_markup(const Font& font, std::string_view markup, double size_px);

/// Draws `markup` onto an 8-bit RGB or RGBA image with its pen origin on the baseline at
/// (x, y), in the OpenCV pixel convention (x right, y down, centre of the top-left pixel at
/// (0, 0)). Only pixels under the outline or the glyphs change; what falls outside the image is
/// clipped. Per pixel, with coverage a = opacity x FreeType coverage of the outline, then of the
/// fill, each layer is composited over the pixel:
///   RGB:  c = a c_text + (1 - a) c
///   RGBA: A = a + (1 - a) A_0,  c = (a c_text + (1 - a) A_0 c_0) / A   (straight alpha),
/// rounded to nearest. Throws PreconditionError for an image of other than 3 or 4 channels, a
/// style outside its ranges or non-finite coordinates; InputError as measure_markup does.
void draw_markup(image::Image& image, const Font& font, std::string_view markup, double x, double y,
                 const TextStyle& style);

}  // namespace quatcam::text

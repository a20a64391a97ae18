#include "text/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_STROKER_H

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <system_error>

#include "base/error.h"

namespace quatcam::text {

// ---- markup ---------------------------------------------------------------------------------

namespace {

[[noreturn]] void markup_error(std::string_view utf8, std::size_t at, const std::string& what) {
  throw InputError(fmt::format("text '{}': at byte {}: {}", utf8, at, what));
}

/// Decodes the UTF-8 code point starting at utf8[at] and advances `at`. Rejects overlong forms,
/// surrogates, values above U+10FFFF and truncated sequences.
char32_t decode_utf8(std::string_view utf8, std::size_t& at) {
  const std::size_t start = at;
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(utf8[i]); };
  const unsigned char b0 = byte(at);
  int extra = 0;
  char32_t cp = 0;
  if (b0 < 0x80) {
    ++at;
    return b0;
  } else if ((b0 & 0xE0) == 0xC0) {
    extra = 1;
    cp = b0 & 0x1Fu;
  } else if ((b0 & 0xF0) == 0xE0) {
    extra = 2;
    cp = b0 & 0x0Fu;
  } else if ((b0 & 0xF8) == 0xF0) {
    extra = 3;
    cp = b0 & 0x07u;
  } else {
    markup_error(utf8, start, fmt::format("malformed UTF-8 (byte 0x{:02x})", b0));
  }
  for (int i = 1; i <= extra; ++i) {
    if (start + static_cast<std::size_t>(i) >= utf8.size() ||
        (byte(start + static_cast<std::size_t>(i)) & 0xC0) != 0x80) {
      markup_error(utf8, start, "malformed UTF-8 (truncated sequence)");
    }
    cp = (cp << 6) | (byte(start + static_cast<std::size_t>(i)) & 0x3Fu);
  }
  constexpr char32_t kMinimum[] = {0, 0x80, 0x800, 0x10000};
  if (cp < kMinimum[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
    markup_error(utf8, start, fmt::format("malformed UTF-8 (invalid code point U+{:04X})",
                                          static_cast<std::uint32_t>(cp)));
  }
  at = start + 1 + static_cast<std::size_t>(extra);
  return cp;
}

/// Letters and digits that an unbraced sub/superscript runs over (see text.h).
bool is_script_char(char32_t c) {
  if ((c >= U'0' && c <= U'9') || (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z')) return true;
  if (c >= 0xC0 && c <= 0x24F) return c != 0xD7 && c != 0xF7;  // Latin letters, not × ÷
  return c >= 0x370 && c <= 0x3FF;                               // Greek and Coptic
}

bool is_escapable(char c) { return c == '_' || c == '^' || c == '{' || c == '}' || c == '\\'; }

}  // namespace

std::vector<TextRun> parse_markup(std::string_view utf8) {
  std::vector<TextRun> runs;
  TextRun plain;
  const auto flush = [&](TextRun& run) {
    if (!run.text.empty()) runs.push_back(run);
    run.text.clear();
  };
  // An escape at `at` (a backslash): the escaped character, or an error.
  const auto escaped = [&](std::size_t& at) -> char32_t {
    if (at + 1 >= utf8.size() || !is_escapable(utf8[at + 1])) {
      markup_error(utf8, at, "a backslash must be followed by one of _ ^ { } \\");
    }
    at += 2;
    return static_cast<char32_t>(utf8[at - 1]);
  };
  std::size_t at = 0;
  while (at < utf8.size()) {
    const char c = utf8[at];
    if (c == '\\') {
      plain.text.push_back(escaped(at));
    } else if (c == '_' || c == '^') {
      flush(plain);
      TextRun script;
      script.shift = c == '_' ? TextRun::Shift::subscript : TextRun::Shift::superscript;
      const std::size_t mark = at++;
      if (at < utf8.size() && utf8[at] == '{') {
        ++at;
        bool closed = false;
        while (at < utf8.size()) {
          const char d = utf8[at];
          if (d == '}') {
            ++at;
            closed = true;
            break;
          }
          if (d == '\\') {
            script.text.push_back(escaped(at));
          } else if (d == '{' || d == '_' || d == '^') {
            markup_error(utf8, at, fmt::format("'{}' inside {{...}} (no nesting; write \\{})", d, d));
          } else {
            script.text.push_back(decode_utf8(utf8, at));
          }
        }
        if (!closed) markup_error(utf8, mark, fmt::format("'{}{{' without a closing '}}'", c));
      } else {
        while (at < utf8.size()) {
          std::size_t next = at;
          const char32_t cp = decode_utf8(utf8, next);
          if (!is_script_char(cp)) break;
          script.text.push_back(cp);
          at = next;
        }
        if (script.text.empty()) {
          markup_error(utf8, mark,
                       fmt::format("'{}' must be followed by letters, digits or {{...}} (write "
                                   "\\{} for a literal '{}')",
                                   c, c, c));
        }
      }
      flush(script);
    } else if (c == '{' || c == '}') {
      markup_error(utf8, at, fmt::format("a bare '{}' (write \\{} for a literal one)", c, c));
    } else {
      plain.text.push_back(decode_utf8(utf8, at));
    }
  }
  flush(plain);
  return runs;
}

// ---- fonts ----------------------------------------------------------------------------------

struct detail::FontFace {
  std::filesystem::path path;
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  FT_Stroker stroker = nullptr;

  ~FontFace() {
    if (stroker) FT_Stroker_Done(stroker);
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  /// Sets the em size in pixels (26.6 fixed point at 72 dpi: points are pixels).
  void set_size(double size_px) {
    const FT_Error e = FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(std::lround(size_px * 64.0)), 72, 72);
    if (e) throw Error(fmt::format("FreeType cannot set size {} px of font '{}' (error {})", size_px, path.string(), e));
  }

  /// Loads the unhinted outline of the glyph of `cp` into face->glyph.
  void load(char32_t cp, std::string_view text) {
    const FT_UInt index = FT_Get_Char_Index(face, cp);
    if (index == 0) {
      throw InputError(fmt::format("text '{}': the font '{}' has no glyph for U+{:04X}", text,
                                   path.string(), static_cast<std::uint32_t>(cp)));
    }
    const FT_Error e = FT_Load_Glyph(face, index, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP);
    if (e) throw Error(fmt::format("FreeType cannot load glyph U+{:04X} of font '{}' (error {})",
                                   static_cast<std::uint32_t>(cp), path.string(), e));
  }
};

Font::Font(const std::filesystem::path& path) : impl_(std::make_unique<detail::FontFace>()) {
  impl_->path = path;
  const std::string hint =
      path == std::filesystem::path(kDefaultFontPath) ? " (install the Debian package fonts-dejavu-core)" : "";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(fmt::format("cannot open font file '{}': no such file{}", path.string(), hint));
  }
  if (FT_Init_FreeType(&impl_->library)) throw Error("cannot initialise FreeType");
  if (const FT_Error e = FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face)) {
    impl_->face = nullptr;
    throw Error(fmt::format("cannot load font file '{}': FreeType error {}{}", path.string(), e, hint));
  }
  if (!FT_IS_SCALABLE(impl_->face)) {
    throw Error(fmt::format("font file '{}' holds no scalable outlines", path.string()));
  }
  if (FT_Stroker_New(impl_->library, &impl_->stroker)) throw Error("cannot create a FreeType stroker");
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

bool Font::has_glyph(char32_t code_point) const { return FT_Get_Char_Index(impl_->face, code_point) != 0; }

const std::filesystem::path& Font::path() const { return impl_->path; }

Font& default_font() {
  thread_local Font font(kDefaultFontPath);
  return font;
}

// ---- layout and drawing -----------------------------------------------------------------------

namespace {

/// One glyph placed relative to the pen origin: x right, y down, in pixels.
struct PlacedGlyph {
  char32_t cp;
  double size_px;
  double x_px;
  double baseline_px;  ///< of its run: 0, or the sub/superscript shift (down positive)
};

struct Layout {
  std::vector<PlacedGlyph> glyphs;
  TextBox box;
};

double run_size(const TextRun& run, double size_px) {
  return run.shift == TextRun::Shift::none ? size_px : kScriptScale * size_px;
}

double run_baseline(const TextRun& run, double size_px) {
  switch (run.shift) {
    case TextRun::Shift::subscript: return kSubscriptDropEm * size_px;
    case TextRun::Shift::superscript: return -kSuperscriptRiseEm * size_px;
    case TextRun::Shift::none: break;
  }
  return 0.0;
}

Layout layout(detail::FontFace& font, std::string_view markup, double size_px) {
  if (!(size_px > 0.0) || !std::isfinite(size_px)) {
    throw PreconditionError("measure_markup", fmt::format("size_px {} must be positive", size_px));
  }
  const std::vector<TextRun> runs = parse_markup(markup);
  const FT_Face face = font.face;
  const double ascender_em = static_cast<double>(face->ascender) / face->units_per_EM;
  const double descender_em = -static_cast<double>(face->descender) / face->units_per_EM;
  Layout out;
  out.box.ascent_px = ascender_em * size_px;
  out.box.descent_px = descender_em * size_px;
  double pen = 0.0;
  for (const TextRun& run : runs) {
    const double size = run_size(run, size_px);
    const double baseline = run_baseline(run, size_px);
    out.box.ascent_px = std::max(out.box.ascent_px, ascender_em * size - baseline);
    out.box.descent_px = std::max(out.box.descent_px, descender_em * size + baseline);
    font.set_size(size);
    for (char32_t cp : run.text) {
      font.load(cp, markup);
      out.glyphs.push_back({cp, size, pen, baseline});
      pen += static_cast<double>(face->glyph->linearHoriAdvance) / 65536.0;  // 16.16 pixels
    }
  }
  out.box.width_px = pen;
  return out;
}

/// A coverage bitmap at an integer image position.
struct Coverage {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<std::uint8_t> alpha;  // width * height, rows top first
};

/// Renders `glyph` (owned; consumed) to a coverage bitmap whose pen origin is image pixel
/// column `x_i`, row `y_i` (integer corners: pixel i covers [i, i + 1)).
Coverage rasterise(FT_Glyph glyph, int x_i, int y_i) {
  Coverage out;
  if (FT_Glyph_To_Bitmap(&glyph, FT_RENDER_MODE_NORMAL, nullptr, 1)) {
    FT_Done_Glyph(glyph);
    throw Error("FreeType cannot rasterise a glyph");
  }
  const auto* bitmap_glyph = reinterpret_cast<FT_BitmapGlyph>(glyph);
  const FT_Bitmap& bitmap = bitmap_glyph->bitmap;
  out.x0 = x_i + bitmap_glyph->left;
  out.y0 = y_i - bitmap_glyph->top;
  out.width = static_cast<int>(bitmap.width);
  out.height = static_cast<int>(bitmap.rows);
  out.alpha.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  for (int r = 0; r < out.height; ++r) {
    const unsigned char* src = bitmap.buffer + static_cast<std::ptrdiff_t>(r) * bitmap.pitch;
    std::copy(src, src + out.width, out.alpha.begin() + static_cast<std::ptrdiff_t>(r) * out.width);
  }
  FT_Done_Glyph(glyph);
  return out;
}

/// Composites `color` with coverage opacity * mask over the image (see draw_markup).
void composite(image::Image& image, const Coverage& mask, const image::Rgb& color, double opacity) {
  const int channels = image.channels;
  for (int r = 0; r < mask.height; ++r) {
    const int y = mask.y0 + r;
    if (y < 0 || y >= image.height) continue;
    std::uint8_t* row = image.row(y);
    for (int c = 0; c < mask.width; ++c) {
      const int x = mask.x0 + c;
      if (x < 0 || x >= image.width) continue;
      const std::uint8_t coverage = mask.alpha[static_cast<std::size_t>(r) * static_cast<std::size_t>(mask.width) + static_cast<std::size_t>(c)];
      if (coverage == 0) continue;
      const double a = opacity * coverage / 255.0;
      std::uint8_t* px = row + static_cast<std::ptrdiff_t>(x) * channels;
      if (channels == 3) {
        for (int k = 0; k < 3; ++k) {
          px[k] = static_cast<std::uint8_t>(std::lround(a * color[static_cast<std::size_t>(k)] + (1.0 - a) * px[k]));
        }
      } else {
        const double a0 = px[3] / 255.0;
        const double a_out = a + (1.0 - a) * a0;
        for (int k = 0; k < 3; ++k) {
          const double v = a_out > 0.0 ? (a * color[static_cast<std::size_t>(k)] + (1.0 - a) * a0 * px[k]) / a_out : px[k];
          px[k] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
        }
        px[3] = static_cast<std::uint8_t>(std::lround(a_out * 255.0));
      }
    }
  }
}

/// Max-combines coverage bitmaps into one covering them all (so overlapping glyphs do not
/// composite twice).
Coverage merge(const std::vector<Coverage>& parts) {
  Coverage out;
  int x1 = INT_MIN, y1 = INT_MIN;
  out.x0 = INT_MAX;
  out.y0 = INT_MAX;
  for (const Coverage& p : parts) {
    if (p.width == 0 || p.height == 0) continue;
    out.x0 = std::min(out.x0, p.x0);
    out.y0 = std::min(out.y0, p.y0);
    x1 = std::max(x1, p.x0 + p.width);
    y1 = std::max(y1, p.y0 + p.height);
  }
  if (x1 == INT_MIN) return Coverage{};
  out.width = x1 - out.x0;
  out.height = y1 - out.y0;
  out.alpha.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height), 0);
  for (const Coverage& p : parts) {
    for (int r = 0; r < p.height; ++r) {
      for (int c = 0; c < p.width; ++c) {
        std::uint8_t& dst = out.alpha[static_cast<std::size_t>(p.y0 - out.y0 + r) * static_cast<std::size_t>(out.width) +
                                      static_cast<std::size_t>(p.x0 - out.x0 + c)];
        dst = std::max(dst, p.alpha[static_cast<std::size_t>(r) * static_cast<std::size_t>(p.width) + static_cast<std::size_t>(c)]);
      }
    }
  }
  return out;
}

}  // namespace

TextBox measure_markup(const Font& font, std::string_view markup, double size_px) {
  return layout(*font.impl_, markup, size_px).box;
}

void draw_markup(image::Image& image, const Font& font, std::string_view markup, double x, double y,
                 const TextStyle& style) {
  if (image.channels != 3 && image.channels != 4) {
    throw PreconditionError("draw_markup", fmt::format("image has {} channels; expected 3 or 4", image.channels));
  }
  if (!(style.outline_px >= 0.0) || !std::isfinite(style.outline_px) || !(style.opacity >= 0.0 && style.opacity <= 1.0) ||
      !std::isfinite(x) || !std::isfinite(y)) {
    throw PreconditionError("draw_markup", fmt::format("outline_px {} must be >= 0, opacity {} within [0, 1], "
                                                       "position ({}, {}) finite",
                                                       style.outline_px, style.opacity, x, y));
  }
  detail::FontFace& impl = *font.impl_;
  const Layout placed = layout(impl, markup, style.size_px);
  // Nothing to draw when even a generous box around the ink misses the image (this also keeps
  // far-off coordinates from overflowing int below): the outline, plus one em for overhangs.
  const double margin = style.outline_px + style.size_px + 2.0;
  if (x + placed.box.width_px + margin < 0.0 || x - margin > image.width ||
      y + placed.box.descent_px + margin < 0.0 || y - placed.box.ascent_px - margin > image.height) {
    return;
  }
  std::vector<Coverage> fills;
  std::vector<Coverage> outlines;
  if (style.outline_px > 0.0) {
    FT_Stroker_Set(impl.stroker, static_cast<FT_Fixed>(std::lround(style.outline_px * 64.0)),
                   FT_STROKER_LINECAP_ROUND, FT_STROKER_LINEJOIN_ROUND, 0);
  }
  for (const PlacedGlyph& g : placed.glyphs) {
    // Continuous image coordinates of the glyph's origin: OpenCV u + 0.5 (pixel i covers
    // [i, i + 1)); the integer part places the bitmap, the fraction shifts the outline.
    const double xc = x + 0.5 + g.x_px;
    const double yc = y + 0.5 + g.baseline_px;
    const double x_floor = std::floor(xc);
    const double y_floor = std::floor(yc);
    impl.set_size(g.size_px);
    impl.load(g.cp, markup);
    FT_Glyph glyph = nullptr;
    if (FT_Get_Glyph(impl.face->glyph, &glyph)) throw Error("FreeType cannot copy a glyph");
    // FreeType's y points up: a baseline lower in the image is a negative shift.
    FT_Vector delta{static_cast<FT_Pos>(std::lround((xc - x_floor) * 64.0)),
                    static_cast<FT_Pos>(-std::lround((yc - y_floor) * 64.0))};
    FT_Glyph_Transform(glyph, nullptr, &delta);
    const int xi = static_cast<int>(x_floor);
    const int yi = static_cast<int>(y_floor);
    if (style.outline_px > 0.0) {
      FT_Glyph stroked = nullptr;
      if (FT_Glyph_Copy(glyph, &stroked)) {
        FT_Done_Glyph(glyph);
        throw Error("FreeType cannot copy a glyph");
      }
      // Both borders: a band of outline_px either side of the contour; the fill covers its
      // inner half, so what shows is the glyph grown by outline_px.
      if (FT_Glyph_Stroke(&stroked, impl.stroker, 1)) {
        FT_Done_Glyph(stroked);
        FT_Done_Glyph(glyph);
        throw Error("FreeType cannot stroke a glyph");
      }
      outlines.push_back(rasterise(stroked, xi, yi));
    }
    fills.push_back(rasterise(glyph, xi, yi));
  }
  if (style.outline_px > 0.0) composite(image, merge(outlines), style.outline_color, style.opacity);
  composite(image, merge(fills), style.color, style.opacity);
}

}  // namespace quatcam::text

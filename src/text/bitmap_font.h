#pragma once
// Text on images without a font dependency: a built-in 5x7 bitmap font (digits, upper-case
// letters, space and . , : ; % ( ) [ ] - + / = < > _ | ' ? !), used for the caption strip of
// difference images and the labels of side-by-side images. Lower-case letters are drawn as
// upper case; any other character is drawn as '?'.

#include <string>
#include <string_view>
#include <vector>

#include "image/color.h"
#include "image/image.h"

namespace quatcam::text {

/// Glyph cell of the font in pixels at scale 1: 5 wide, 7 high; characters advance by
/// kGlyphAdvance (one blank column), lines by kLineAdvance (two blank rows).
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;
inline constexpr int kLineAdvance = 9;
/// Margin in pixels (at any scale) around the text of a caption strip.
inline constexpr int kCaptionMargin = 4;
/// Background of caption strips and of the padding of side-by-side images.
inline constexpr image::Rgb kCaptionBackground = {24, 24, 24};
/// Colour of caption text.
inline constexpr image::Rgb kCaptionText = {255, 255, 255};

/// Width in pixels of `text` drawn at `scale`: characters * kGlyphAdvance * scale - scale
/// (no blank column after the last one); 0 for an empty text.
int text_width(std::string_view text, int scale);

/// Draws `text` into an 8-bit RGB image with its top-left corner at (x, y): every lit pixel of
/// a glyph becomes a scale x scale block of `colour`, nothing else is touched; what falls
/// outside the image is clipped. Character i starts at x + i * kGlyphAdvance * scale.
/// Throws PreconditionError unless image has 3 channels and scale >= 1.
void draw_text(image::Image& image, int x, int y, std::string_view text, int scale, const image::Rgb& colour);

/// The scale captions use for an image `width` pixels wide: 1 below 640 pixels, else 2.
int caption_scale(int width);

/// `image` (8-bit RGB) with a caption strip below it: background kCaptionBackground, one line of
/// text per entry of `lines` in kCaptionText at caption_scale(image.width), kCaptionMargin
/// pixels from the strip's edges, lines kLineAdvance * scale apart. The result is
/// max(image.width, longest line + 2 margins) wide (the image sits at the top left, any extra
/// width in kCaptionBackground) and image.height + 2 margins + (lines * kLineAdvance - 2) *
/// scale high. No lines: the image unchanged. Throws PreconditionError unless image has 3
/// channels.
image::Image with_caption(const image::Image& image, const std::vector<std::string>& lines);

}  // namespace quatcam::text

#pragma once
// Shrinking images for thumbnails (the HTML report of `quatcam compare --report`).

#include "image/image.h"

namespace quatcam::image {

/// The integer shrink factor downscale_box uses to fit `width` into `max_width`:
/// f = ceil(width / max_width), at least 1 (1 when width <= max_width).
/// Throws PreconditionError unless width >= 1 and max_width >= 1.
int downscale_factor(int width, int max_width);

/// `image` shrunk by a box filter to at most `max_width` pixels wide, keeping the aspect ratio:
/// with f = downscale_factor(width, max_width), output pixel (X, Y) is the mean of the f x f
/// block of input pixels x in [f X, f X + f), y in [f Y, f Y + f), each block clipped to the
/// image, so the result is ceil(width / f) x ceil(height / f) (both sides divided by the same f;
/// the last block of a row or column may be smaller and averages only the pixels it holds).
/// Means are rounded to nearest, halves up. Without alpha every channel is averaged alone.
/// With alpha (2 or 4 channels), alpha is the plain mean and each colour channel is weighted
/// by alpha (sum c a / sum a, straight alpha in and out), so a transparent pixel's colour does
/// not bleed into its visible neighbours; a fully transparent block keeps the plain mean of
/// its colours. f = 1 returns the image unchanged. Same channels as the input.
/// Throws PreconditionError for an empty image or max_width < 1.
Image downscale_box(const Image& image, int max_width);

}  // namespace quatcam::image

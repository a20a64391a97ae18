#pragma once
// Pixel buffers: the 8-bit Image that the renderer fills and PNG files hold, and the 16-bit
// Image16 in which 16-bit PNGs are read and images are compared without losing precision.
//
// Layout of both: rows top to bottom, pixels left to right, channels interleaved, no padding.
// channels: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA (in that order). Colour values are whatever the
// producer wrote (sRGB for renders); alpha is straight (not premultiplied), 0 transparent.
// An 8-bit value v is the 16-bit value v * 257 (0 -> 0, 255 -> 65535), exactly.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

namespace quatcam::image {

namespace detail {
/// Throws PreconditionError for a row index outside [0, height). Out of line: keeps row() small.
[[noreturn]] void throw_bad_row(const char* function, int y, int height);
/// Number of samples width * height * channels, or throws PreconditionError naming `function`
/// when width or height < 1, channels not in 1..4, or the product would overflow size_t.
std::size_t checked_sample_count(const char* function, int width, int height, int channels);

/// The names PreconditionErrors give for ImageOf<T>'s functions, as the type is spelled.
template <class T>
struct ImageNames;
template <>
struct ImageNames<std::uint8_t> {
  static constexpr const char* constructor = "Image::Image";
  static constexpr const char* row = "Image::row";
};
template <>
struct ImageNames<std::uint16_t> {
  static constexpr const char* constructor = "Image16::Image16";
  static constexpr const char* row = "Image16::row";
};
}  // namespace detail

/// A pixel buffer of samples T, rows top to bottom, channels interleaved. channels: 1 grey,
/// 2 grey+alpha, 3 RGB, 4 RGBA. Used as Image (8-bit) and Image16 (16-bit) below.
template <class T>
struct ImageOf {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<T> pixels;  // width * height * channels samples

  ImageOf() = default;
  /// A zero-filled image (black; transparent where there is alpha). Throws PreconditionError
  /// when width or height < 1, channels is not 1..4, or the buffer size would overflow.
  ImageOf(int width_, int height_, int channels_)
      : width(width_),
        height(height_),
        channels(channels_),
        pixels(detail::checked_sample_count(detail::ImageNames<T>::constructor, width_, height_,
                                            channels_),
               0) {}

  /// First sample of row y (0 = top). Throws PreconditionError unless 0 <= y < height.
  T* row(int y) {
    if (y < 0 || y >= height) detail::throw_bad_row(detail::ImageNames<T>::row, y, height);
    return pixels.data() + static_cast<std::size_t>(y) * row_samples();
  }
  /// First sample of row y (0 = top). Throws PreconditionError unless 0 <= y < height.
  const T* row(int y) const {
    if (y < 0 || y >= height) detail::throw_bad_row(detail::ImageNames<T>::row, y, height);
    return pixels.data() + static_cast<std::size_t>(y) * row_samples();
  }
  /// Samples per row: width * channels.
  std::size_t row_samples() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  }

  friend bool operator==(const ImageOf&, const ImageOf&) = default;
};

/// 8-bit image, values 0..255: what the renderer fills and PNG files hold.
using Image = ImageOf<std::uint8_t>;
/// 16-bit image with the layout of Image; values 0..65535. The common form for comparing
/// 8- and 16-bit PNGs without losing precision.
using Image16 = ImageOf<std::uint16_t>;

/// Exact widening: each 8-bit value v becomes v * 257 (so 255 -> 65535). Same channels.
Image16 to_image16(const Image& image);

/// Narrowing with rounding to nearest: v16 -> round(v16 / 257), i.e. (v16 + 128) / 257 (no
/// value lies exactly half-way, 257 being odd). Inverse of to_image16. Same channels.
Image to_image8(const Image16& image);

/// The same picture with `channels` channels (1..4): grey g -> RGB (g, g, g); RGB -> grey by
/// Rec. 601 luma 0.299 R + 0.587 G + 0.114 B, rounded; a missing alpha is opaque (255);
/// dropping alpha discards it (no compositing). Throws PreconditionError for channels not 1..4.
Image convert_channels(const Image& image, int channels);
/// As convert_channels(const Image&, int), in 16 bits (missing alpha is 65535).
Image16 convert_channels(const Image16& image, int channels);

/// Prints "Image(WxH, N channels)", so that a failing test reads plainly.
std::ostream& operator<<(std::ostream& out, const Image& image);
/// Prints "Image16(WxH, N channels)".
std::ostream& operator<<(std::ostream& out, const Image16& image);

}  // namespace quatcam::image

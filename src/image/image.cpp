#include "image/image.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <ostream>

#include "base/error.h"

namespace quatcam::image {
namespace detail {

void throw_bad_row(const char* function, int y, int height) {
  throw PreconditionError(function, fmt::format("row {} outside [0, {})", y, height));
}

std::size_t checked_sample_count(const char* function, int width, int height, int channels) {
  if (width < 1 || height < 1)
    throw PreconditionError(function, fmt::format("size {}x{} must be at least 1x1", width, height));
  if (channels < 1 || channels > 4)
    throw PreconditionError(function, fmt::format("channels {} must be 1..4", channels));
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  const auto c = static_cast<std::size_t>(channels);
  // w * h fits in 64 bits (both below 2^31); only the channel factor can overflow.
  if (w * h > std::numeric_limits<std::size_t>::max() / c)
    throw PreconditionError(function, fmt::format("size {}x{}x{} overflows", width, height, channels));
  return w * h * c;
}

}  // namespace detail

namespace {

void check_channels(const char* function, int channels) {
  if (channels < 1 || channels > 4)
    throw PreconditionError(function, fmt::format("channels {} must be 1..4", channels));
}

// One pixel in, one pixel out, any channel layout; `opaque` is the maximum value (255 or 65535).
template <typename Sample>
void convert_pixel(const Sample* in, int in_channels, Sample* out, int out_channels, Sample opaque) {
  const bool in_colour = in_channels >= 3;
  const bool in_alpha = in_channels == 2 || in_channels == 4;
  const Sample alpha = in_alpha ? in[in_channels - 1] : opaque;
  Sample r = in[0];
  Sample g = in_colour ? in[1] : in[0];
  Sample b = in_colour ? in[2] : in[0];
  switch (out_channels) {
    case 1:
    case 2: {
      // Rec. 601 luma, as in ITU-R BT.601 and MATLAB's rgb2gray.
      const double luma = in_colour ? 0.299 * r + 0.587 * g + 0.114 * b : static_cast<double>(r);
      out[0] = static_cast<Sample>(std::lround(luma));
      if (out_channels == 2) out[1] = alpha;
      break;
    }
    default:
      out[0] = r;
      out[1] = g;
      out[2] = b;
      if (out_channels == 4) out[3] = alpha;
      break;
  }
}

template <typename ImageT, typename Sample>
ImageT convert_channels_impl(const ImageT& image, int channels, Sample opaque, const char* function) {
  check_channels(function, channels);
  if (image.channels == channels) return image;
  ImageT out(image.width, image.height, channels);
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const auto in_c = static_cast<std::size_t>(image.channels);
  const auto out_c = static_cast<std::size_t>(channels);
  for (std::size_t i = 0; i < n; ++i)
    convert_pixel(image.pixels.data() + i * in_c, image.channels, out.pixels.data() + i * out_c,
                  channels, opaque);
  return out;
}

}  // namespace

Image16 to_image16(const Image& image) {
  Image16 out;
  out.width = image.width;
  out.height = image.height;
  out.channels = image.channels;
  out.pixels.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    out.pixels[i] = static_cast<std::uint16_t>(image.pixels[i] * 257);
  return out;
}

Image to_image8(const Image16& image) {
  Image out;
  out.width = image.width;
  out.height = image.height;
  out.channels = image.channels;
  out.pixels.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    out.pixels[i] = static_cast<std::uint8_t>((image.pixels[i] + 128u) / 257u);
  return out;
}

Image convert_channels(const Image& image, int channels) {
  return convert_channels_impl(image, channels, std::uint8_t{255}, "convert_channels");
}

Image16 convert_channels(const Image16& image, int channels) {
  return convert_channels_impl(image, channels, std::uint16_t{65535}, "convert_channels");
}

std::ostream& operator<<(std::ostream& out, const Image& image) {
  return out << fmt::format("Image({}x{}, {} channels)", image.width, image.height, image.channels);
}

std::ostream& operator<<(std::ostream& out, const Image16& image) {
  return out << fmt::format("Image16({}x{}, {} channels)", image.width, image.height,
                            image.channels);
}

}  // namespace quatcam::image

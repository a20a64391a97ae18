#include "image/downscale.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

#include "base/error.h"

namespace quatcam::image {

int downscale_factor(int width, int max_width) {
  if (width < 1 || max_width < 1)
    throw PreconditionError("downscale_factor",
                            fmt::format("width {} and max_width {} must be at least 1", width,
                                        max_width));
  return (width + max_width - 1) / max_width;
}

Image downscale_box(const Image& image, int max_width) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != detail::checked_sample_count("downscale_box", image.width,
                                                          image.height, image.channels))
    throw PreconditionError("downscale_box",
                            fmt::format("image {}x{}x{} is empty or inconsistent", image.width,
                                        image.height, image.channels));
  if (max_width < 1)
    throw PreconditionError("downscale_box", fmt::format("max_width {} must be at least 1",
                                                         max_width));
  const int f = downscale_factor(image.width, max_width);
  if (f == 1) return image;
  const int channels = image.channels;
  const bool has_alpha = channels == 2 || channels == 4;
  const int colours = has_alpha ? channels - 1 : channels;
  Image out((image.width + f - 1) / f, (image.height + f - 1) / f, channels);
  // Rounded mean sum / n, halves up; sums fit in 64 bits for any block (n <= 2^62 / 255^2).
  const auto mean = [](std::uint64_t sum, std::uint64_t n) {
    return static_cast<std::uint8_t>((2 * sum + n) / (2 * n));
  };
  for (int oy = 0; oy < out.height; ++oy) {
    const int y0 = oy * f;
    const int y1 = std::min(y0 + f, image.height);
    for (int ox = 0; ox < out.width; ++ox) {
      const int x0 = ox * f;
      const int x1 = std::min(x0 + f, image.width);
      std::uint64_t plain[4] = {0, 0, 0, 0};
      std::uint64_t weighted[3] = {0, 0, 0};
      for (int y = y0; y < y1; ++y) {
        const std::uint8_t* row = image.row(y);
        for (int x = x0; x < x1; ++x) {
          const std::uint8_t* p = row + static_cast<std::size_t>(x) * static_cast<std::size_t>(channels);
          for (int c = 0; c < channels; ++c) plain[c] += p[c];
          if (has_alpha)
            for (int c = 0; c < colours; ++c)
              weighted[c] += std::uint64_t{p[c]} * std::uint64_t{p[channels - 1]};
        }
      }
      const auto n = static_cast<std::uint64_t>(y1 - y0) * static_cast<std::uint64_t>(x1 - x0);
      std::uint8_t* q = out.row(oy) + static_cast<std::size_t>(ox) * static_cast<std::size_t>(channels);
      const std::uint64_t alpha_sum = has_alpha ? plain[channels - 1] : 0;
      for (int c = 0; c < colours; ++c)
        q[c] = has_alpha && alpha_sum > 0 ? mean(weighted[c], alpha_sum) : mean(plain[c], n);
      if (has_alpha) q[channels - 1] = mean(alpha_sum, n);
    }
  }
  return out;
}

}  // namespace quatcam::image

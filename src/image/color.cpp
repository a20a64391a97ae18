#include "image/color.h"

#include <cmath>

namespace quatcam::image {

Eigen::Vector3f srgb_to_linear(const Eigen::Vector3f& srgb) {
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const float v = srgb[c];
    out[c] = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  }
  return out;
}

}  // namespace quatcam::image

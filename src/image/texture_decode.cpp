#include "image/texture_decode.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "base/error.h"
#include "image/environment_map.h"

// The one translation unit that compiles stb_image. Only decoding from memory is needed: file
// reading stays ours (the error says why a file cannot be read), so stdio is left out.
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
// /usr/include/stb is a system directory: stb_image's own warnings stay out of our build.
#include <stb/stb_image.h>

namespace quatcam::image {
namespace {

/// The side limit of render::kMaxImageSide; image may not include render, so it is repeated
/// here (a texture larger than any framebuffer quatcam makes is refused as input).
constexpr int kMaxTextureSide = 16384;

/// The bytes of `file`; InputError "cannot read ROLE 'FILE': REASON".
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& file, std::string_view role) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read {} '{}': {}", role, file.string(), std::strerror(errno)));
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(fmt::format("cannot read {} '{}': {}", role, file.string(), std::strerror(errno)));
  return bytes;
}

}  // namespace

Image decode_texture(std::span<const std::uint8_t> encoded, std::string_view what) {
  if (encoded.empty()) throw InputError(fmt::format("cannot decode texture {}: it is empty", what));
  if (encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError(fmt::format("cannot decode texture {}: {} bytes is too large", what, encoded.size()));
  }
  int width = 0;
  int height = 0;
  int channels_in_file = 0;
  const int length = static_cast<int>(encoded.size());
  if (stbi_info_from_memory(encoded.data(), length, &width, &height, &channels_in_file) == 0) {
    throw InputError(fmt::format("cannot decode texture {}: {}", what, stbi_failure_reason()));
  }
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) {
    throw InputError(fmt::format("cannot decode texture {}: {}x{} pixels is outside 1…{} per side",
                                 what, width, height, kMaxTextureSide));
  }
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(encoded.data(), length, &width, &height, &channels_in_file, 4),
      stbi_image_free);
  if (!pixels) throw InputError(fmt::format("cannot decode texture {}: {}", what, stbi_failure_reason()));
  Image out(width, height, 4);
  std::memcpy(out.pixels.data(), pixels.get(), out.pixels.size());
  return out;
}

Image decode_texture_file(const std::filesystem::path& file) {
  return decode_texture(read_file_bytes(file, "texture"), fmt::format("'{}'", file.string()));
}

RadianceMap decode_radiance_file(const std::filesystem::path& file) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(file, "environment");
  const auto fail = [&](const std::string& reason) {
    return InputError(fmt::format("cannot decode environment '{}': {}", file.string(), reason));
  };
  if (bytes.empty()) throw fail("it is empty");
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw fail("it is too large");
  const int length = static_cast<int>(bytes.size());
  if (!stbi_is_hdr_from_memory(bytes.data(), length)) throw fail("not a Radiance .hdr (RGBE) file");
  int width = 0;
  int height = 0;
  int channels = 0;
  if (stbi_info_from_memory(bytes.data(), length, &width, &height, &channels) == 0) throw fail(stbi_failure_reason());
  if (width < 2 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) {
    throw fail(fmt::format("{}x{} pixels is outside 2…{} per side", width, height, kMaxTextureSide));
  }
  if (width != 2 * height) {
    throw fail(fmt::format("{}x{} pixels; an equirectangular map is twice as wide as it is high", width, height));
  }
  const std::unique_ptr<float, void (*)(void*)> pixels(
      stbi_loadf_from_memory(bytes.data(), length, &width, &height, &channels, 3), stbi_image_free);
  if (!pixels) throw fail(stbi_failure_reason());
  RadianceMap map;
  map.width = width;
  map.height = height;
  map.rgb.assign(pixels.get(), pixels.get() + static_cast<std::size_t>(width) * height * 3);
  for (const float v : map.rgb) {
    if (!(v >= 0.0f) || !std::isfinite(v)) throw fail(fmt::format("it holds the value {}; radiance is finite and >= 0", v));
  }
  return map;
}

}  // namespace quatcam::image

#pragma once
// Texture images of model files decoded into pixel buffers: PNG, JPEG, TGA, BMP, PSD, GIF,
// HDR (as 8-bit), PIC and PNM, through stb_image (Debian's libstb-dev).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "image/image.h"

namespace quatcam::image {

/// Decodes an encoded image (the bytes of a PNG, JPEG, … file) into an 8-bit RGBA Image
/// (4 channels, rows top first, straight alpha; grey becomes (g, g, g), a missing alpha 255).
/// 16-bit files are narrowed to 8 bits. `what` names the source in the error (a file name,
/// "embedded texture *0 of 'box.glb'"). Throws InputError "cannot decode texture WHAT: REASON"
/// (stb_image's reason: "unknown image type", "corrupt JPEG", …) for bytes it cannot decode,
/// also for empty input and for images wider or taller than render::kMaxImageSide (16384).
Image decode_texture(std::span<const std::uint8_t> encoded, std::string_view what);

/// Reads and decodes a texture file as decode_texture does. Throws InputError "cannot read
/// texture 'FILE': REASON" when the file cannot be read, or decode_texture's error.
Image decode_texture_file(const std::filesystem::path& file);

}  // namespace quatcam::image

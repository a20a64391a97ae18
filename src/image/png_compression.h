#pragma once
// The PNG compression setting (`render.png.compression`, `--png-compression`): plain data, so
// that the scene module may hold it without depending on the PNG writer.

#include <optional>
#include <string_view>

namespace quatcam::image {

/// How hard write_png and encode_png (png_io.h) compress. Each setting is deterministic (the
/// same image gives the same bytes on every run and thread), and `standard` gives the files of
/// every quatcam before the setting existed.
///  - fast: zlib level 4 and the Sub row filter alone, for renders at the speed of the GPU;
///  - standard ("default"): zlib level 6 and libpng's adaptive choice among all five filters;
///  - small: zlib level 9 and the adaptive filters, for archives (several times slower).
/// Measured speeds and sizes: docs/performance.md.
enum class PngCompression { fast, standard, small };

/// The setting of a scene file's or command line's name: "fast", "default" or "small";
/// nullopt for any other text.
std::optional<PngCompression> parse_png_compression(std::string_view name);
/// "fast", "default" or "small".
std::string_view png_compression_name(PngCompression compression);

}  // namespace quatcam::image

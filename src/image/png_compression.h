#pragma once
// The PNG compression setting (`render.png.compression`, `--png-compression`): plain data, so
// that the scene module may hold it without depending on the PNG writer.

#include <optional>
#include <string_view>

namespace quatcam::image {

/// How hard write_png and encode_png (png_io.h) compress. Each setting is deterministic (the
/// same image gives the same bytes on every run and thread). The image data is deflated by
/// libdeflate (image/detail/png_encode.h):
///  - fast: level 2 and the Up row filter, for renders at the speed of the GPU;
///  - standard ("default"): level 6 and the Up filter, files as small as libpng's at zlib 6
///    with its adaptive filters (the files of quatcam before libdeflate) or smaller;
///  - small: level 12 and libpng's adaptive choice among all five filters, for archives (tens
///    of times slower).
/// Measured speeds and sizes: docs/performance.md.
enum class PngCompression { fast, standard, small };

/// The setting of a scene file's or command line's name: "fast", "default" or "small";
/// nullopt for any other text.
std::optional<PngCompression> parse_png_compression(std::string_view name);
/// "fast", "default" or "small".
std::string_view png_compression_name(PngCompression compression);

}  // namespace quatcam::image

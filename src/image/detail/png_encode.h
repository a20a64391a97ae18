#pragma once
// The PNG writer behind image::encode_png (png_io.h): the container written by hand, the image
// data deflated by libdeflate. Only png_io.cpp includes this header.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image/png_compression.h"
#include "image/png_io.h"

namespace quatcam::image::detail {

/// The PNG row filter types (PNG specification, section 9.2).
enum class PngFilter : std::uint8_t { none = 0, sub = 1, up = 2, average = 3, paeth = 4 };

/// How one PngCompression setting filters and deflates (docs/performance.md has the measured
/// speed and size of each): `adaptive` picks each row's filter by libpng's heuristic, the
/// least sum of the filtered bytes taken as signed; otherwise every row uses `filter`.
struct PngEncoding {
  int libdeflate_level;  ///< 1 … 12
  bool adaptive;
  PngFilter filter;
};

/// The encoding of each setting: fast {2, Up}, default {6, Up}, small {12, adaptive}.
PngEncoding png_encoding(PngCompression compression);

/// A whole PNG file: signature, IHDR (non-interlaced; colour type grey, grey+alpha, RGB or
/// RGBA for channels 1 … 4), pHYs when pixels_per_metre > 0 (both axes, unit metre), one
/// chunk per text entry in order (tEXt for an ASCII value, else an uncompressed iTXt with empty
/// language and translated key), the rows filtered as `encoding` says and deflated as IDAT chunks of at most
/// 1 MiB, IEND. The chunks and their order are those libpng's png_write_info / png_write_end
/// write for the same settings. Text and dpi are checked by the caller. Throws quatcam::Error
/// when libdeflate cannot start (out of memory).
std::string encode_png_file(int width, int height, int channels, int bit_depth, const std::uint8_t* rows,
                            const std::vector<PngText>& text, std::uint32_t pixels_per_metre,
                            const PngEncoding& encoding);

}  // namespace quatcam::image::detail

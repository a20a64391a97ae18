#pragma once
// The baseline PNG encoder of the benchmarks: plain libpng at zlib 6 with its default row
// filters (adaptive among all five), 8-bit RGB, no text chunks, in memory. What quatcam's
// `default` wrote before libdeflate, and what the floor (render_floor.cpp) writes.

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace quatcam::bench {

inline void libpng_append(png_structp png, png_bytep data, std::size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
inline void libpng_no_flush(png_structp) {}

/// The PNG file of `height` rows of width x 3 bytes; row(y) gives the y-th row from the top.
/// Exits with a message when libpng fails (a benchmark, not the library: no error recovery).
template <class RowAt>
std::string libpng_zlib6(int width, int height, RowAt row) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    std::fputs("libpng could not start\n", stderr);
    std::exit(2);
  }
  png_set_write_fn(png, &out, libpng_append, libpng_no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, row(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace quatcam::bench

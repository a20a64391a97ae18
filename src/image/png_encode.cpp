#include "image/detail/png_encode.h"

#include <fmt/format.h>
#include <libdeflate.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "base/error.h"
#include "image/detail/deflate.h"

// libpng cannot take image data deflated elsewhere, so the container is written here: a PNG is
// the 8-byte signature and a list of chunks (length, 4-letter type, data, CRC-32 of type and
// data). libdeflate deflates the filtered rows in one call, 2-4x faster than zlib at the same
// level and as small or smaller (measured on rendered frames: docs/performance.md).

namespace quatcam::image::detail {
namespace {

constexpr std::size_t kMaxIdatChunk = std::size_t{1} << 20;  // any size up to 2^31 - 1 is valid

void put_u32(std::string& out, std::uint32_t v) {
  const char bytes[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                         static_cast<char>(v)};
  out.append(bytes, 4);
}

void put_chunk(std::string& out, const char (&type)[5], const void* data, std::size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.append(type, 4);
  out.append(static_cast<const char*>(data), size);
  const std::uint32_t crc =
      libdeflate_crc32(0, out.data() + type_at, 4 + size);  // CRC-32 over type and data
  put_u32(out, crc);
}

void put_chunk(std::string& out, const char (&type)[5], const std::string& data) {
  put_chunk(out, type, data.data(), data.size());
}

bool is_ascii(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

inline std::uint8_t paeth_predictor(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  return static_cast<std::uint8_t>(pb <= pc ? b : c);
}

/// Filters one row: `prev` is the row above (all zero for the first row), `out` gets n bytes.
/// Plain loops over bytes, which the compiler vectorises (paeth aside).
void filter_row(PngFilter filter, const std::uint8_t* row, const std::uint8_t* prev, std::size_t n,
                std::size_t bpp, std::uint8_t* out) {
  const std::size_t left = std::min(bpp, n);
  switch (filter) {
    case PngFilter::none: std::memcpy(out, row, n); return;
    case PngFilter::sub:
      std::memcpy(out, row, left);
      for (std::size_t i = bpp; i < n; ++i) out[i] = static_cast<std::uint8_t>(row[i] - row[i - bpp]);
      return;
    case PngFilter::up:
      for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>(row[i] - prev[i]);
      return;
    case PngFilter::average:
      for (std::size_t i = 0; i < left; ++i) out[i] = static_cast<std::uint8_t>(row[i] - (prev[i] >> 1));
      for (std::size_t i = bpp; i < n; ++i)
        out[i] = static_cast<std::uint8_t>(row[i] - ((row[i - bpp] + prev[i]) >> 1));
      return;
    case PngFilter::paeth:
      for (std::size_t i = 0; i < left; ++i) out[i] = static_cast<std::uint8_t>(row[i] - prev[i]);  // a = c = 0
      for (std::size_t i = bpp; i < n; ++i)
        out[i] = static_cast<std::uint8_t>(row[i] - paeth_predictor(row[i - bpp], prev[i], prev[i - bpp]));
      return;
  }
}

/// libpng's heuristic for choosing a row's filter: the sum of the filtered bytes read as
/// signed, |(int8_t)b|, smallest wins (PNG specification, section 12.8).
std::uint64_t signed_byte_sum(const std::uint8_t* bytes, std::size_t n) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int v = static_cast<std::int8_t>(bytes[i]);
    sum += static_cast<std::uint64_t>(v < 0 ? -v : v);
  }
  return sum;
}

/// Rows filtered as the IDAT data holds them before deflating, into `out` ((row_bytes + 1) x
/// height bytes): per row one filter-type byte, then the filtered bytes. `rows` are `height`
/// packed rows of `row_bytes` bytes (16-bit samples big-endian), `pixel_bytes` bytes per pixel
/// (the left neighbour's distance).
void filter_rows(const std::uint8_t* rows, std::size_t row_bytes, std::size_t height, std::size_t pixel_bytes,
                 const PngEncoding& encoding, std::uint8_t* out) {
  const std::vector<std::uint8_t> zeros(row_bytes, 0);  // the row above the first
  std::vector<std::uint8_t> trial(encoding.adaptive ? row_bytes : 0);
  for (std::size_t y = 0; y < height; ++y) {
    const std::uint8_t* row = rows + y * row_bytes;
    const std::uint8_t* prev = y > 0 ? row - row_bytes : zeros.data();
    std::uint8_t* dst = out + y * (row_bytes + 1);
    PngFilter filter = encoding.filter;
    if (encoding.adaptive) {
      std::uint64_t best = 0;
      for (const PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::average, PngFilter::paeth}) {
        filter_row(f, row, prev, row_bytes, pixel_bytes, trial.data());
        const std::uint64_t sum = signed_byte_sum(trial.data(), row_bytes);
        if (f == PngFilter::none || sum < best) {
          best = sum;
          filter = f;
          std::memcpy(dst + 1, trial.data(), row_bytes);
        }
      }
    } else {
      filter_row(filter, row, prev, row_bytes, pixel_bytes, dst + 1);
    }
    dst[0] = static_cast<std::uint8_t>(filter);
  }
}

}  // namespace

PngEncoding png_encoding(PngCompression compression) {
  switch (compression) {
    case PngCompression::fast: return {2, false, PngFilter::up};
    case PngCompression::small: return {12, true, PngFilter::up};
    case PngCompression::standard: break;
  }
  return {6, false, PngFilter::up};
}

std::string encode_png_file(int width, int height, int channels, int bit_depth, const std::uint8_t* rows,
                            const std::vector<PngText>& text, std::uint32_t pixels_per_metre,
                            const PngEncoding& encoding) {
  static constexpr std::uint8_t kColorTypes[] = {0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  const std::size_t pixel_bytes = static_cast<std::size_t>(channels) * static_cast<std::size_t>(bit_depth / 8);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * pixel_bytes;
  // Both buffers are this thread's, kept for its next frame.
  thread_local std::vector<std::uint8_t> filtered_buffer;
  thread_local std::vector<std::uint8_t> deflated_buffer;
  const std::size_t filtered_size = (row_bytes + 1) * static_cast<std::size_t>(height);
  std::uint8_t* filtered = scratch(filtered_buffer, filtered_size);
  filter_rows(rows, row_bytes, static_cast<std::size_t>(height), pixel_bytes, encoding, filtered);

  // First into a buffer of an eighth of the input (rendered frames deflate to 2-5 %), so that
  // each encoder thread does not hold a second frame's worth of memory; an image that does not
  // fit (noise) is deflated again into libdeflate's bound.
  libdeflate_compressor* deflater = thread_compressor(encoding.libdeflate_level, "a PNG");
  std::size_t capacity = filtered_size / 8 + 4096;
  std::uint8_t* deflated = scratch(deflated_buffer, capacity);
  std::size_t deflated_size = libdeflate_zlib_compress(deflater, filtered, filtered_size, deflated, capacity);
  if (deflated_size == 0) {
    capacity = libdeflate_zlib_compress_bound(deflater, filtered_size);
    deflated = scratch(deflated_buffer, capacity);
    deflated_size = libdeflate_zlib_compress(deflater, filtered, filtered_size, deflated, capacity);
  }
  if (deflated_size == 0) throw Error("cannot encode a PNG: libdeflate's output exceeded its own bound");

  std::string out;
  out.reserve(deflated_size + 1024);
  out.append("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(width));
  put_u32(ihdr, static_cast<std::uint32_t>(height));
  const char ihdr_tail[5] = {static_cast<char>(bit_depth), static_cast<char>(kColorTypes[channels - 1]),
                             0 /* deflate */, 0 /* adaptive filtering */, 0 /* not interlaced */};
  ihdr.append(ihdr_tail, 5);
  put_chunk(out, "IHDR", ihdr);
  if (pixels_per_metre > 0) {
    std::string phys;
    put_u32(phys, pixels_per_metre);
    put_u32(phys, pixels_per_metre);
    phys.push_back(1);  // unit: metre
    put_chunk(out, "pHYs", phys);
  }
  for (const auto& [key, value] : text) {
    std::string data = key;
    if (is_ascii(value)) {
      data.push_back('\0');
      data += value;
      put_chunk(out, "tEXt", data);
    } else {
      // keyword, NUL, compression flag 0, method 0, empty language tag, NUL, empty translated
      // keyword, NUL, UTF-8 text
      data.append("\0\0\0\0\0", 5);
      data += value;
      put_chunk(out, "iTXt", data);
    }
  }
  for (std::size_t at = 0; at < deflated_size; at += kMaxIdatChunk) {
    put_chunk(out, "IDAT", deflated + at, std::min(kMaxIdatChunk, deflated_size - at));
  }
  put_chunk(out, "IEND", "", 0);
  return out;
}

}  // namespace quatcam::image::detail

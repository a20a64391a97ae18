#include "image/png_io.h"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <ostream>
#include <system_error>

#include "base/atomic_file.h"
#include "base/error.h"
#include "image/detail/png_encode.h"

// libpng reports errors by longjmp. C++ and longjmp meet safely only where the jump skips no
// object with a non-trivial destructor, so every libpng call that may fail runs inside one of
// the small `*_c` functions below: each sets the jump target, holds only pointers and plain
// structs, and turns a failure into `false` with the message copied into a PngFailure. The C++
// functions around them own the memory, the FILE and the libpng structs through RAII guards,
// and throw after the `*_c` function has returned normally.

namespace quatcam::image {
namespace {

namespace fs = std::filesystem;

// Largest image the readers accept: 2^28 pixels (16384 x 16384) and 65535 per side. Above that a
// PNG is refused with an InputError before any pixel memory is allocated, so a hostile header
// cannot ask for terabytes.
constexpr png_uint_32 kMaxReadSide = 65535;
constexpr std::size_t kMaxReadPixels = std::size_t{1} << 28;

// Filled by the libpng callbacks; trivially destructible, so it may live across setjmp.
struct PngFailure {
  char message[512] = {};
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* failure = static_cast<PngFailure*>(png_get_error_ptr(png));
  std::snprintf(failure->message, sizeof failure->message, "%s", message ? message : "unknown");
  png_longjmp(png, 1);
}

// Warnings (an ancillary chunk with a bad CRC, an odd colour profile) do not stop reading; the
// pixels are still what the file holds. They are dropped rather than printed: the library does
// no logging.
void on_png_warning(png_structp, png_const_charp) {}

// ---- writing (image/detail/png_encode.h: the container by hand, libdeflate) ---------------

void check_text(const std::vector<PngText>& text) {
  for (const auto& [key, value] : text) {
    bool ok = !key.empty() && key.size() <= 79 && key.front() != ' ' && key.back() != ' ' &&
              key.find("  ") == std::string::npos;
    for (const char c : key) ok = ok && c >= 0x20 && c <= 0x7e;
    if (!ok)
      throw PreconditionError("write_png",
                              fmt::format("text key '{}' must be 1..79 printable ASCII characters "
                                          "without leading, trailing or double spaces",
                                          key));
    if (value.find('\0') != std::string::npos)
      throw PreconditionError("write_png", fmt::format("text value for '{}' contains NUL", key));
  }
}

std::string errno_text(int error) { return std::generic_category().message(error); }

std::string encode_png_bytes(int width, int height, int channels, int bit_depth, const std::uint8_t* bytes,
                             const std::vector<PngText>& text, std::optional<double> dpi,
                             PngCompression compression) {
  check_text(text);
  if (dpi && !(*dpi > 0.0 && *dpi <= 1e6)) {
    throw PreconditionError("write_png", fmt::format("dpi {} must be within (0, 1e6]", *dpi));
  }
  // 0.0254 m per inch; at least 1 so that a tiny dpi still writes a chunk.
  const std::uint32_t pixels_per_metre =
      dpi ? std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(*dpi / 0.0254))) : 0;

  return detail::encode_png_file(width, height, channels, bit_depth, bytes, text, pixels_per_metre,
                                 detail::png_encoding(compression));
}

void check_writable(const char* function, int width, int height, int channels,
                    std::size_t samples) {
  const std::size_t expected = detail::checked_sample_count(function, width, height, channels);
  if (samples != expected)
    throw PreconditionError(function, fmt::format("{}x{}x{} image holds {} samples, expected {}",
                                                  width, height, channels, samples, expected));
}

// ---- reading ---------------------------------------------------------------------------------

struct MemorySource {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t offset = 0;
};

void read_from_memory(png_structp png, png_bytep out, std::size_t length) {
  auto* source = static_cast<MemorySource*>(png_get_io_ptr(png));
  if (source->size - source->offset < length) png_error(png, "file ends early (truncated PNG)");
  std::memcpy(out, source->data + source->offset, length);
  source->offset += length;
}

struct HeaderInfo {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;   // after the transforms: 1..4
  int bit_depth = 0;  // after the transforms: 8 or 16
  std::size_t row_bytes = 0;
};

// No object with a destructor in this frame (see the note at the top).
bool read_header_c(png_structp png, png_infop info, MemorySource* source, HeaderInfo* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, source, read_from_memory);
  png_set_user_limits(png, kMaxReadSide, kMaxReadSide);
  png_read_info(png, info);
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  // Every format becomes grey, grey+alpha, RGB or RGBA of 8 or 16 bits.
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out->width = png_get_image_width(png, info);
  out->height = png_get_image_height(png, info);
  out->channels = png_get_channels(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  out->row_bytes = png_get_rowbytes(png, info);
  return true;
}

// No object with a destructor in this frame (see the note at the top).
bool read_rows_c(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);  // the same info: text after the image data joins the text before
  return true;
}

struct ReadStructGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStructGuard() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

struct Decoded {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 0;               // 8 or 16
  std::vector<std::uint8_t> bytes;  // rows packed, 16-bit samples big-endian as in the file
  std::vector<PngText> text;
  std::optional<double> dpi;  // from a pHYs chunk in metres
};

[[noreturn]] void throw_input(const fs::path& path, const std::string& message) {
  throw InputError(SourceLoc{path.string(), 0, 0}, message);
}

std::vector<std::uint8_t> read_file(const fs::path& path) {
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw_input(path, fmt::format("cannot open PNG file: {}", errno_text(errno)));
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0)
    bytes.insert(bytes.end(), buffer, buffer + got);
  const bool failed = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (failed) throw_input(path, fmt::format("cannot read PNG file: {}", errno_text(error)));
  return bytes;
}

std::string latin1_to_utf8(const char* text) {
  std::string out;
  for (const char* p = text; *p; ++p) {
    const auto c = static_cast<unsigned char>(*p);
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else {
      out += static_cast<char>(0xc0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3f));
    }
  }
  return out;
}

/// Refuses a chunk whose declared length runs past the end of the file, before libpng sees it:
/// libpng allocates and fills a buffer of the declared length first (a 93-byte file whose tEXt
/// chunk claimed 704 MB took 690 MB and 9 s; found by tests/fuzz png_fuzz, the input is in its
/// corpus). Each chunk is length (4 bytes, big-endian), type (4), data (length), CRC (4).
void check_chunk_lengths(const fs::path& path, const std::vector<std::uint8_t>& file) {
  std::size_t at = 8;  // after the signature
  while (at + 8 <= file.size()) {
    const std::size_t length = (std::size_t{file[at]} << 24) | (std::size_t{file[at + 1]} << 16) |
                               (std::size_t{file[at + 2]} << 8) | std::size_t{file[at + 3]};
    std::string type(reinterpret_cast<const char*>(file.data() + at + 4), 4);
    for (char& c : type) c = std::isalpha(static_cast<unsigned char>(c)) ? c : '?';  // a type is 4 letters
    if (length > file.size() - at - 8) {
      throw_input(path, fmt::format("corrupt PNG: chunk '{}' at byte {} declares {} bytes, but the file "
                                    "ends {} bytes after it (truncated or not a PNG)",
                                    type, at, length, file.size() - at - 8));
    }
    if (type == "IEND") return;
    at += 12 + length;
  }
}

Decoded decode(const fs::path& path) {
  const std::vector<std::uint8_t> file = read_file(path);
  if (file.size() < 8 || png_sig_cmp(file.data(), 0, 8) != 0)
    throw_input(path, file.empty() ? "not a PNG file (the file is empty)"
                                   : "not a PNG file (no PNG signature)");
  check_chunk_lengths(path, file);

  PngFailure failure;
  ReadStructGuard png;
  png.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, on_png_error, on_png_warning);
  if (png.png) png.info = png_create_info_struct(png.png);
  if (!png.png || !png.info)
    throw Error(fmt::format("cannot read '{}': libpng could not start (out of memory)",
                            path.string()));

  MemorySource source{file.data(), file.size(), 0};
  HeaderInfo header;
  if (!read_header_c(png.png, png.info, &source, &header))
    throw_input(path, fmt::format("corrupt PNG: {}", failure.message));

  const std::size_t pixels = std::size_t{header.width} * std::size_t{header.height};
  if (pixels > kMaxReadPixels)
    throw_input(path, fmt::format("PNG of {}x{} pixels is larger than the {} pixels accepted",
                                  header.width, header.height, kMaxReadPixels));
  const std::size_t expected_row_bytes = std::size_t{header.width} *
                                         static_cast<std::size_t>(header.channels) *
                                         static_cast<std::size_t>(header.bit_depth / 8);
  if ((header.bit_depth != 8 && header.bit_depth != 16) || header.channels < 1 ||
      header.channels > 4 || header.row_bytes != expected_row_bytes)
    throw Error(fmt::format("reading '{}': libpng gave an unexpected layout ({} channels, {} bits)",
                            path.string(), header.channels, header.bit_depth));

  Decoded out;
  out.width = static_cast<int>(header.width);
  out.height = static_cast<int>(header.height);
  out.channels = header.channels;
  out.bit_depth = header.bit_depth;
  out.bytes.resize(header.row_bytes * header.height);
  std::vector<png_bytep> rows(header.height);
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = out.bytes.data() + y * header.row_bytes;
  if (!read_rows_c(png.png, png.info, rows.data()))
    throw_input(path, fmt::format("corrupt PNG: {}", failure.message));

  png_uint_32 x_per_unit = 0, y_per_unit = 0;
  int unit = PNG_RESOLUTION_UNKNOWN;
  if (png_get_pHYs(png.png, png.info, &x_per_unit, &y_per_unit, &unit) &&
      unit == PNG_RESOLUTION_METER && x_per_unit > 0) {
    out.dpi = x_per_unit * 0.0254;
  }

  png_textp text = nullptr;
  int text_count = 0;
  png_get_text(png.png, png.info, &text, &text_count);
  for (int i = 0; i < text_count; ++i) {
    const png_text& chunk = text[i];
    const bool utf8 = chunk.compression == PNG_ITXT_COMPRESSION_NONE ||
                      chunk.compression == PNG_ITXT_COMPRESSION_zTXt;
    out.text.push_back({latin1_to_utf8(chunk.key),
                        utf8 ? std::string(chunk.text ? chunk.text : "")
                             : latin1_to_utf8(chunk.text ? chunk.text : "")});
  }
  return out;
}

}  // namespace

std::optional<PngCompression> parse_png_compression(std::string_view name) {
  if (name == "fast") return PngCompression::fast;
  if (name == "default") return PngCompression::standard;
  if (name == "small") return PngCompression::small;
  return std::nullopt;
}

std::string_view png_compression_name(PngCompression compression) {
  switch (compression) {
    case PngCompression::fast: return "fast";
    case PngCompression::small: return "small";
    case PngCompression::standard: break;
  }
  return "default";
}

std::ostream& operator<<(std::ostream& out, const PngText& text) {
  return out << fmt::format("{{\"{}\", \"{}\"}}", text.key, text.value);
}

std::string encode_png(const Image& image, const std::vector<PngText>& text, std::optional<double> dpi,
                       PngCompression compression) {
  check_writable("encode_png", image.width, image.height, image.channels, image.pixels.size());
  return encode_png_bytes(image.width, image.height, image.channels, 8, image.pixels.data(), text, dpi,
                          compression);
}

void write_png(const fs::path& path, const Image& image, const std::vector<PngText>& text,
               std::optional<double> dpi, PngCompression compression) {
  check_writable("write_png", image.width, image.height, image.channels, image.pixels.size());
  // Whole or not at all: the file is encoded in memory, then written to a temporary file
  // beside `path` and renamed over it.
  base::write_file_atomic(path, encode_png_bytes(image.width, image.height, image.channels, 8,
                                                 image.pixels.data(), text, dpi, compression));
}

std::string encode_png(const Image16& image, const std::vector<PngText>& text, std::optional<double> dpi,
                       PngCompression compression) {
  check_writable("encode_png", image.width, image.height, image.channels, image.pixels.size());
  std::vector<std::uint8_t> bytes(image.pixels.size() * 2);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    bytes[2 * i] = static_cast<std::uint8_t>(image.pixels[i] >> 8);  // PNG is big-endian
    bytes[2 * i + 1] = static_cast<std::uint8_t>(image.pixels[i] & 0xff);
  }
  return encode_png_bytes(image.width, image.height, image.channels, 16, bytes.data(), text, dpi, compression);
}

void write_png(const fs::path& path, const Image16& image, const std::vector<PngText>& text,
               std::optional<double> dpi, PngCompression compression) {
  check_writable("write_png", image.width, image.height, image.channels, image.pixels.size());
  base::write_file_atomic(path, encode_png(image, text, dpi, compression));
}

Image16 read_png16(const fs::path& path) {
  const Decoded decoded = decode(path);
  Image16 out(decoded.width, decoded.height, decoded.channels);
  if (decoded.bit_depth == 16) {
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
      out.pixels[i] =
          static_cast<std::uint16_t>((decoded.bytes[2 * i] << 8) | decoded.bytes[2 * i + 1]);
  } else {
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
      out.pixels[i] = static_cast<std::uint16_t>(decoded.bytes[i] * 257);
  }
  return out;
}

Image read_png(const fs::path& path) {
  Decoded decoded = decode(path);
  if (decoded.bit_depth == 16) {
    Image out(decoded.width, decoded.height, decoded.channels);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
      const unsigned v16 = (unsigned{decoded.bytes[2 * i]} << 8) | decoded.bytes[2 * i + 1];
      out.pixels[i] = static_cast<std::uint8_t>((v16 + 128u) / 257u);  // as to_image8
    }
    return out;
  }
  Image out;
  out.width = decoded.width;
  out.height = decoded.height;
  out.channels = decoded.channels;
  out.pixels = std::move(decoded.bytes);
  return out;
}

std::vector<PngText> read_png_text(const fs::path& path) { return decode(path).text; }

bool is_complete_png(const fs::path& path) {
  constexpr unsigned char kHead[16] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  constexpr unsigned char kEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::ifstream in(path, std::ios::binary);
  char head[sizeof kHead] = {};
  char end[sizeof kEnd] = {};
  if (!in.read(head, sizeof head)) return false;
  // Signature + IHDR (8 + 25 bytes), at least, before the IEND chunk.
  if (!in.seekg(0, std::ios::end)) return false;
  const std::streamoff size = in.tellg();
  if (size < 33 + static_cast<std::streamoff>(sizeof kEnd)) return false;
  if (!in.seekg(size - static_cast<std::streamoff>(sizeof kEnd)) || !in.read(end, sizeof end)) return false;
  const auto same = [](const char* got, const unsigned char* want, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (static_cast<unsigned char>(got[i]) != want[i]) return false;
    return true;
  };
  return same(head, kHead, sizeof kHead) && same(end, kEnd, sizeof kEnd);
}

std::optional<double> read_png_dpi(const fs::path& path) { return decode(path).dpi; }

bool is_png_file(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".png") return true;
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  if (!in.read(signature, sizeof signature)) return false;
  constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return std::equal(std::begin(signature), std::end(signature), std::begin(kSignature),
                    [](char a, unsigned char b) { return static_cast<unsigned char>(a) == b; });
}

}  // namespace quatcam::image

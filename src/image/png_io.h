#pragma once
// PNG files: an atomic, deterministic writer (the container written by quatcam, the image data
// deflated by libdeflate: image/detail/png_encode.h) and readers for every PNG format (libpng,
// which stays inside png_io.cpp).

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.h"
#include "image/png_compression.h"

namespace quatcam::image {

/// One text chunk, e.g. {"Software", "quatcam 0.1.0"}. Both strings are UTF-8.
struct PngText {
  std::string key;
  std::string value;

  friend bool operator==(const PngText&, const PngText&) = default;
};

/// Prints {"key", "value"}.
std::ostream& operator<<(std::ostream& out, const PngText& text);

/// Writes an 8-bit PNG of image.channels channels (grey, grey+alpha, RGB, RGBA), non-interlaced,
/// with one text chunk per entry of `text`, in order: tEXt when the value is ASCII, iTXt (UTF-8)
/// otherwise. Keys must be 1..79 printable ASCII characters without leading, trailing or double
/// spaces (the PNG rule, restricted to ASCII); values must not contain NUL.
/// Whole or not at all: writes a temporary file in the same folder, then renames it over `path`;
/// on any failure the temporary file is removed and nothing is left at `path` that was not
/// there before. (Atomic against failures of this process, not against a power cut: no fsync.)
/// Deterministic: no tIME chunk, fixed deflate level and filters (`compression`), so the same
/// image, text and compression give a byte-identical file.
/// With `dpi`, a pHYs chunk records the resolution so that print and layout software sizes the
/// image (width / dpi inches): pixels per metre round(dpi / 0.0254), both axes, unit metre
/// (PNG has no per-inch unit; read_png_dpi gives back dpi within 0.0254/2 dpi). Without, no
/// pHYs chunk.
/// Throws PreconditionError for an empty image, a bad key or a dpi outside (0, 1e6], and
/// quatcam::Error naming the path and the reason (errno text) when the file cannot be written.
void write_png(const std::filesystem::path& path, const Image& image,
               const std::vector<PngText>& text = {}, std::optional<double> dpi = std::nullopt,
               PngCompression compression = PngCompression::standard);

/// As write_png(path, const Image&, text, dpi, compression), writing a 16-bit PNG.
void write_png(const std::filesystem::path& path, const Image16& image,
               const std::vector<PngText>& text = {}, std::optional<double> dpi = std::nullopt,
               PngCompression compression = PngCompression::standard);

/// The bytes write_png(path, image, text, dpi, compression) writes, in memory: for encoding on
/// worker threads and writing the files in order elsewhere (base::write_file_atomic). Safe to
/// call from several threads at once. Throws PreconditionError as write_png does, and
/// quatcam::Error when libdeflate cannot start (out of memory).
std::string encode_png(const Image& image, const std::vector<PngText>& text = {},
                       std::optional<double> dpi = std::nullopt,
                       PngCompression compression = PngCompression::standard);

/// As encode_png(const Image&, …), a 16-bit PNG (write_png's bytes for an Image16).
std::string encode_png(const Image16& image, const std::vector<PngText>& text = {},
                       std::optional<double> dpi = std::nullopt,
                       PngCompression compression = PngCompression::standard);

/// The resolution a PNG's pHYs chunk records, in dots per inch (pixels per metre x 0.0254,
/// the horizontal value), or nullopt without a pHYs chunk or with one of unknown unit (aspect
/// ratio only). Throws as read_png does.
std::optional<double> read_png_dpi(const std::filesystem::path& path);

/// Reads any PNG into 8 bits per sample. The channels follow the file: grey 1, grey+alpha 2,
/// RGB 3, RGBA 4; palette becomes RGB, or RGBA when it has a tRNS chunk; a tRNS chunk on grey
/// or RGB adds an alpha channel. Grey of 1, 2 or 4 bits is scaled to 0..255 (1-bit 1 -> 255);
/// 16-bit samples are rounded to nearest (v16 + 128) / 257, as to_image8 does. Interlaced files
/// are de-interlaced. Sample values are as stored: no gamma or colour-profile conversion.
/// Throws InputError naming the file for a missing or unreadable file, a file that is not a
/// PNG, and a corrupt or truncated PNG (with libpng's message).
Image read_png(const std::filesystem::path& path);

/// Reads any PNG without losing precision, for comparison: channels as read_png gives them,
/// 16-bit samples as stored, 8-bit (and smaller) samples widened exactly by v * 257
/// (as to_image16 does). Throws as read_png does.
Image16 read_png16(const std::filesystem::path& path);

/// Whether `path` names a PNG by its name or its contents: the name ends in ".png" (any case),
/// or the file starts with the 8-byte PNG signature. False for a file that cannot be read (and
/// is not named .png). Never throws. For choosing between image and other comparisons.
bool is_png_file(const std::filesystem::path& path);

/// Whether `path` is a whole PNG file as far as its ends show: the 8-byte PNG signature at the
/// start, an IHDR chunk next and the 12-byte IEND chunk (length 0, "IEND", its CRC) at the
/// end. A file cut short anywhere (a copy interrupted, a disk full, another program's write)
/// lacks the IEND chunk at its end; quatcam's own writes are atomic and never leave one. Reads
/// 33 bytes, not the image: damage inside a file of the right ends is not detected (read_png
/// does that). False for a file that cannot be read. Never throws.
bool is_complete_png(const std::filesystem::path& path);

/// The text chunks of a PNG (tEXt, zTXt and iTXt, before and after the image data), in file
/// order. tEXt and zTXt are Latin-1 in the file and returned as UTF-8. Throws as read_png does.
std::vector<PngText> read_png_text(const std::filesystem::path& path);

}  // namespace quatcam::image

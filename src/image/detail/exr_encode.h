#pragma once
// The OpenEXR writer behind image::encode_exr (ground_truth_files.h): OpenEXRCore writes the
// header, the offset table and the chunks; ZIP chunks are deflated by ISA-L's igzip (or
// libdeflate) instead of OpenEXR's zlib. Only ground_truth_files.cpp and the EXR benchmark
// include this header.

#include <string>
#include <vector>

namespace quatcam::image::detail {

/// Who deflates the ZIP chunks (zlib streams either way, which every OpenEXR reader inflates).
enum class ZipDeflater {
  /// Intel ISA-L's igzip at its level 1 (libisal-dev, x86-64): on rendered 1080p depth and
  /// normal frames (bench/exr_bench.cpp, docs/performance.md) about 0.3 times libdeflate level
  /// 1's CPU for 4-10 % more bytes. Where quatcam is built without ISA-L (it is not in Debian
  /// for every architecture), libdeflate is used instead.
  isal,
  libdeflate,  ///< libdeflate at zip_level: level 1 writes zlib level 2's bytes in 0.35 times its CPU
};

/// The libdeflate level of ZIP chunks (encode_exr's ExrCompression::zip without ISA-L). Each
/// level up costs 15-20 % more CPU for at most 3 % (depth) or 0.5 % (normals) fewer bytes.
inline constexpr int kExrZipLevel = 1;

/// Whether this build has ISA-L (ZipDeflater::isal works; otherwise it means libdeflate).
bool have_isal() noexcept;

/// An OpenEXR scanline file (one part, no name, no time stamp; the attributes
/// exr_initialize_required_attr_simple sets: data and display window (0, 0)-(width-1,
/// height-1), increasing y, pixel aspect 1) of 32-bit float channels `channel_names`, channel k
/// of pixel (u, v) read at values[(v * width + u) * pixel_stride_floats + k]. `zip_level` 0:
/// no compression (a chunk a scanline); 1 … 12: ZIP (16 scanlines a chunk) deflated by
/// `deflater` (libdeflate at that level; igzip at its level 1 whatever it is), a chunk that does
/// not get smaller stored as it is. Checked by the
/// caller: width, height >= 1, 1 … pixel_stride_floats names, the size of `values`. Throws
/// quatcam::Error "cannot encode OpenEXR: …" with OpenEXRCore's message when it fails.
std::string encode_exr_file(const float* values, int width, int height, int pixel_stride_floats,
                            const std::vector<std::string>& channel_names, int zip_level,
                            ZipDeflater deflater = ZipDeflater::isal);

}  // namespace quatcam::image::detail

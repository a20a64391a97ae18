#pragma once
// File formats of per-pixel ground truth (docs/ground-truth.md), encoded in memory so that they
// are written whole (base::write_file_atomic) on the frame writer's threads:
//  - NumPy .npy (format version 1.0: the magic, a little-endian header dict, raw data), float32;
//  - OpenEXR through OpenEXRCore (libopenexr's C API): 32-bit float channels, ZIP (deflated by
//    libdeflate) or no compression, no time stamps;
//  - Middlebury .flo optical flow ("PIEH", width, height, then (du, dv) float32 per pixel);
//  - the Middlebury colour-wheel picture of a flow field (Baker et al., "A Database and
//    Evaluation Methodology for Optical Flow", colorcode.cpp).
// Every array is rows top first, `channels` values per pixel, pixel (u, v) at v * width + u.

#include <span>
#include <string>
#include <vector>

#include "image/image.h"

namespace quatcam::image {

/// A NumPy .npy file of dtype '<f4' and shape (height, width) for channels 1, else (height,
/// width, channels), C order. Throws PreconditionError when values.size() differs from
/// width * height * channels or a dimension is < 1.
std::string encode_npy(const std::vector<float>& values, int width, int height, int channels);

/// How encode_exr compresses: ZIP (16 scanlines a chunk, OpenEXR's byte split and predictor,
/// deflated by libdeflate at level 1 instead of OpenEXR 3.1's zlib: docs/performance.md has the
/// measured speed and size), or not at all (about 2 times the bytes of ZIP).
enum class ExrCompression { zip, none };

/// An OpenEXR scanline file of 32-bit float channels named `channel_names` (1 to 4; e.g. {"Z"}
/// for depth, {"R", "G", "B"} for normals), compressed as `compression` says, any OpenEXR reader
/// reads it. Channel k of pixel (u, v) is values[(v * width + u) * pixel_stride_floats + k]:
/// a stride above the channel count skips the rest of each pixel (e.g. RGBA read back, RGB
/// written). The same values give the same bytes. Throws PreconditionError when values.size()
/// differs from width * height * pixel_stride_floats, a dimension is < 1 or the stride is below
/// the channel count, and quatcam::Error "cannot encode OpenEXR: …" when libopenexr fails.
std::string encode_exr(std::span<const float> values, int width, int height, int pixel_stride_floats,
                       const std::vector<std::string>& channel_names, ExrCompression compression = ExrCompression::zip);

/// encode_exr of `channel_names.size()` floats a pixel, packed.
std::string encode_exr(const std::vector<float>& values, int width, int height,
                       const std::vector<std::string>& channel_names,
                       ExrCompression compression = ExrCompression::zip);

/// A Middlebury .flo file: "PIEH" as float 202021.25, int32 width, int32 height, then (du, dv)
/// float32 per pixel, little-endian. Throws PreconditionError when flow.size() != 2 w h.
std::string encode_flo(const std::vector<float>& flow, int width, int height);

/// The colour-wheel picture of a flow field (Middlebury's colorcode: hue the direction, saturation
/// the length over the frame's largest known length, which is returned in `max_length`); unknown
/// flow (a component above 1e9, or not finite) is black. 8-bit RGB.
Image flow_picture(const std::vector<float>& flow, int width, int height, double* max_length = nullptr);

}  // namespace quatcam::image

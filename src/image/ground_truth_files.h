#pragma once
// File formats of per-pixel ground truth (docs/ground-truth.md), encoded in memory so that they
// are written whole (base::write_file_atomic) on the frame writer's threads:
//  - NumPy .npy (format version 1.0: the magic, a little-endian header dict, raw data), float32;
//  - OpenEXR through libopenexr: 32-bit float channels, ZIP (zlib level 2) or no compression,
//    no time stamps;
//  - Middlebury .flo optical flow ("PIEH", width, height, then (du, dv) float32 per pixel);
//  - the Middlebury colour-wheel picture of a flow field (Baker et al., "A Database and
//    Evaluation Methodology for Optical Flow", colorcode.cpp).
// Every array is rows top first, `channels` values per pixel, pixel (u, v) at v * width + u.

#include <string>
#include <vector>

#include "image/image.h"

namespace quatcam::image {

/// A NumPy .npy file of dtype '<f4' and shape (height, width) for channels 1, else (height,
/// width, channels), C order. Throws PreconditionError when values.size() differs from
/// width * height * channels or a dimension is < 1.
std::string encode_npy(const std::vector<float>& values, int width, int height, int channels);

/// How encode_exr compresses: ZIP (16 scanlines a block, zlib level 2: about 1.5 times as fast as
/// zlib's default level 6 for 1.5 % more bytes; level 4 was 10 % slower for 1.5 % fewer), or not
/// at all (4 to 7 times faster again, about 2 times the bytes of ZIP).
enum class ExrCompression { zip, none };

/// An OpenEXR scanline file of 32-bit float channels named `channel_names` (1 to 4; e.g. {"Z"}
/// for depth, {"R", "G", "B"} for normals), compressed as `compression` says. The same values
/// give the same bytes. Throws PreconditionError as encode_npy does, and quatcam::Error when
/// libopenexr fails.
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

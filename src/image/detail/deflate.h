#pragma once
// libdeflate's compressors and the scratch buffers of the image encoders that deflate (PNG image
// data: png_encode.cpp; OpenEXR ZIP chunks: exr_encode.cpp), kept per thread for its later
// frames. Only those files include this header.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

struct libdeflate_compressor;

namespace quatcam::image::detail {

/// This thread's libdeflate compressor at `level` (1 … 12), made with the thread's first use of
/// that level (level 12 allocates several megabytes; a compressor may not be shared between
/// threads). Throws quatcam::Error "cannot encode <what>: libdeflate could not start at level
/// N (out of memory)".
libdeflate_compressor* thread_compressor(int level, std::string_view what);

/// `bytes` of `buffer`, a buffer reused by later encodings: not zero-filled when it has held as
/// many (no page faults nor memset per frame). Never shrinks.
std::uint8_t* scratch(std::vector<std::uint8_t>& buffer, std::size_t bytes);

}  // namespace quatcam::image::detail

#include "image/detail/exr_encode.h"

#include <fmt/format.h>
#include <libdeflate.h>
#include <openexr.h>
#if QUATCAM_HAVE_ISAL
#include <isa-l/igzip_lib.h>
#endif

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>

#include "base/error.h"
#include "image/detail/deflate.h"

// OpenEXRCore (libopenexr's C API) writes the file: the header, the chunk offset table and the
// chunks, each chunk packed by the library (per scanline, per channel in the file's sorted
// channel order, little-endian floats). OpenEXR 3.1 deflates ZIP chunks with zlib only, a third
// of a ground-truth run's CPU; here the pipeline's compress step is replaced by the same ZIP
// with ISA-L's igzip (or libdeflate), whose zlib streams any OpenEXR reader decompresses.

namespace quatcam::image::detail {
namespace {

/// The file as OpenEXRCore writes it (pwrite-like: the offset table is written last, at its
/// place after the header), and the first error message it reported.
struct Sink {
  std::string data;
  std::string message;
};

int64_t write_to_memory(exr_const_context_t, void* user_data, const void* buffer, uint64_t size, uint64_t offset,
                        exr_stream_error_func_ptr_t) {
  auto& out = static_cast<Sink*>(user_data)->data;
  try {
    if (offset == out.size()) {
      out.append(static_cast<const char*>(buffer), size);  // the usual case: at the end, no zero-fill first
    } else {
      if (offset + size > out.size()) out.resize(offset + size);
      std::memcpy(out.data() + offset, buffer, size);
    }
  } catch (const std::exception&) {
    return -1;  // out of memory: OpenEXRCore reports a write error
  }
  return static_cast<int64_t>(size);
}

/// The Sink of the file this thread is encoding: OpenEXRCore calls its error handler on the
/// thread that failed, with the context's lock held (so the handler may not ask the context
/// for its user data).
thread_local Sink* t_sink = nullptr;

void keep_message(exr_const_context_t, exr_result_t, const char* message) {
  if (!t_sink || !message || !t_sink->message.empty()) return;
  try {
    t_sink->message = message;
  } catch (const std::exception&) {
    // out of memory for the message: the error code's default text is reported instead
  }
}

/// The chunk's pixels into the packed buffer as the file holds them: per scanline, per channel
/// (in the file's order) its floats, little-endian (the machines quatcam builds for are). Instead
/// of OpenEXRCore 3.1's generic packer, which takes about 10 ns a float from interleaved pixels
/// (60 ms of a 1080p normal frame): a copy per row, or per float where pixels interleave.
exr_result_t pack_floats(exr_encode_pipeline_t* pipe) {
  static_assert(std::endian::native == std::endian::little);
  auto* out = static_cast<std::uint8_t*>(pipe->packed_buffer);
  for (int y = 0; y < pipe->chunk.height; ++y) {
    for (int c = 0; c < pipe->channel_count; ++c) {
      const exr_coding_channel_info_t& channel = pipe->channels[c];
      const std::uint8_t* row = channel.encode_from_ptr + static_cast<std::ptrdiff_t>(y) * channel.user_line_stride;
      const auto width = static_cast<std::size_t>(channel.width);
      if (channel.user_pixel_stride == 4) {
        std::memcpy(out, row, 4 * width);
      } else {
        const auto stride = static_cast<std::size_t>(channel.user_pixel_stride);
        for (std::size_t x = 0; x < width; ++x) std::memcpy(out + 4 * x, row + stride * x, 4);
      }
      out += 4 * width;
    }
  }
  pipe->packed_bytes = static_cast<std::uint64_t>(out - static_cast<std::uint8_t*>(pipe->packed_buffer));
  return EXR_ERR_SUCCESS;
}

/// This thread's ZIP buffers, reused by every chunk and by its later files.
struct ZipChunks {
  libdeflate_compressor* compressor = nullptr;  // with ZipDeflater::libdeflate
  bool isal = false;
  std::vector<std::uint8_t> predicted;
  std::vector<std::uint8_t> deflated;
  std::vector<std::uint8_t> isal_level;  // igzip's level-1 hash tables
};

/// `n` bytes of `in` deflated into a zlib stream at `out` of at most `room` bytes: its size, or
/// 0 when it does not fit (the chunk is then stored).
std::size_t zlib_deflate(ZipChunks& zip, const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t room) {
#if QUATCAM_HAVE_ISAL
  if (zip.isal) {
    isal_zstream stream{};  // zeroed: the init leaves some fields (hist_bits) as they were
    isal_deflate_stateless_init(&stream);
    stream.next_in = const_cast<std::uint8_t*>(in);  // igzip only reads it
    stream.avail_in = static_cast<std::uint32_t>(n);
    stream.next_out = out;
    stream.avail_out = static_cast<std::uint32_t>(room);
    stream.gzip_flag = IGZIP_ZLIB;
    stream.end_of_stream = 1;
    stream.flush = NO_FLUSH;
    stream.level = 1;
    stream.level_buf = zip.isal_level.data();
    stream.level_buf_size = static_cast<std::uint32_t>(zip.isal_level.size());
    return isal_deflate_stateless(&stream) == COMP_OK ? stream.total_out : 0;  // STATELESS_OVERFLOW: store it
  }
#endif
  return libdeflate_zlib_compress(zip.compressor, in, n, out, room);
}

/// OpenEXR's ZIP compression of one packed chunk (Imf::Zip, OpenEXRCore's internal_zip.c) with
/// igzip or libdeflate: the bytes split into those at even offsets, then those at odd offsets; each byte
/// after the first replaced by t[i] - t[i-1] + 128 (mod 256) of that sequence; deflated as a
/// zlib stream. A chunk that does not get smaller is stored as it is (a reader takes a chunk of
/// the unpacked size as uncompressed). The buffers stay ours: compressed_alloc_size 0 tells the
/// pipeline it owns no compressed buffer (it frees only buffers with a size).
exr_result_t zip_chunk(exr_encode_pipeline_t* pipe) {
  auto& zip = *static_cast<ZipChunks*>(pipe->encoding_user_data);
  const std::size_t n = pipe->packed_bytes;
  const auto* packed = static_cast<const std::uint8_t*>(pipe->packed_buffer);
  std::uint8_t* t = nullptr;
  std::uint8_t* out = nullptr;
  try {
    t = scratch(zip.predicted, n);
    out = scratch(zip.deflated, n);
  } catch (const std::exception&) {
    return EXR_ERR_OUT_OF_MEMORY;
  }
  // Split and predictor in one pass: t is the split sequence s with s[i] = packed[2 i] for
  // i < half, s[half + j] = packed[2 j + 1], differenced.
  const std::size_t half = (n + 1) / 2;
  const auto delta = [](std::uint8_t now, std::uint8_t before) { return static_cast<std::uint8_t>(now - before + 128); };
  t[0] = packed[0];
  for (std::size_t i = 1; i < half; ++i) t[i] = delta(packed[2 * i], packed[2 * i - 2]);
  if (n > 1) {
    t[half] = delta(packed[1], packed[2 * half - 2]);
    for (std::size_t j = 1; j < n / 2; ++j) t[half + j] = delta(packed[2 * j + 1], packed[2 * j - 1]);
  }
  // Room for n - 1 bytes: 0 when the stream would not be smaller than the chunk.
  const std::size_t deflated = n > 1 ? zlib_deflate(zip, t, n, out, n - 1) : 0;
  if (deflated == 0) {
    pipe->compressed_buffer = pipe->packed_buffer;
    pipe->compressed_bytes = n;
  } else {
    pipe->compressed_buffer = out;
    pipe->compressed_bytes = deflated;
  }
  pipe->compressed_alloc_size = 0;
  return EXR_ERR_SUCCESS;
}

/// The context and the encode pipeline, released however the encoding ends.
class Writer {
 public:
  explicit Writer(Sink& sink) : sink_(sink) {}
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() {
    if (encoding_) {
      pipe_.compressed_buffer = nullptr;  // ours (ZipChunks) or the packed buffer: not the pipeline's to free
      exr_encoding_destroy(ctxt_, &pipe_);
    }
    if (ctxt_) exr_finish(&ctxt_);  // after a failure: the file is dropped anyway
  }

  void check(exr_result_t result) const {
    if (result == EXR_ERR_SUCCESS) return;
    throw Error(fmt::format("cannot encode OpenEXR: {}",
                            sink_.message.empty() ? exr_get_default_error_message(result) : sink_.message));
  }

  exr_context_t& context() { return ctxt_; }
  exr_encode_pipeline_t& pipe() { return pipe_; }
  bool& encoding() { return encoding_; }

  void finish() {
    if (encoding_) {
      pipe_.compressed_buffer = nullptr;
      encoding_ = false;
      check(exr_encoding_destroy(ctxt_, &pipe_));
    }
    exr_context_t ctxt = ctxt_;
    ctxt_ = nullptr;
    check(exr_finish(&ctxt));
  }

 private:
  Sink& sink_;
  exr_context_t ctxt_ = nullptr;
  exr_encode_pipeline_t pipe_ = EXR_ENCODE_PIPELINE_INITIALIZER;
  bool encoding_ = false;
};

}  // namespace

bool have_isal() noexcept { return QUATCAM_HAVE_ISAL != 0; }

std::string encode_exr_file(const float* values, int width, int height, int pixel_stride_floats,
                            const std::vector<std::string>& channel_names, int zip_level, ZipDeflater deflater) {
  const std::int64_t pixel_stride_bytes = std::int64_t{4} * pixel_stride_floats;
  const std::int64_t line_stride_bytes = pixel_stride_bytes * width;
  if (line_stride_bytes > INT32_MAX) {  // OpenEXRCore's strides are int32
    throw PreconditionError("encode_exr", fmt::format("a row of {} bytes; at most 2^31 - 1", line_stride_bytes));
  }
  thread_local ZipChunks zip;
  zip.isal = have_isal() && deflater == ZipDeflater::isal;
#if QUATCAM_HAVE_ISAL
  if (zip_level > 0 && zip.isal && zip.isal_level.empty()) zip.isal_level.resize(ISAL_DEF_LVL1_DEFAULT);
#endif
  if (zip_level > 0 && !zip.isal) zip.compressor = thread_compressor(zip_level, "OpenEXR");

  Sink sink;
  struct Current {
    explicit Current(Sink* sink) { t_sink = sink; }
    ~Current() { t_sink = nullptr; }
  } current(&sink);
  // What an uncompressed file takes, so that the file never grows by a copy (of a 1080p normal
  // frame: 25 MB and its page faults again): the pixels, per chunk its 8-byte offset in the
  // table and its 8-byte y and size, and the header (a few hundred bytes).
  const std::size_t lines_per_chunk = zip_level > 0 ? 16 : 1;
  const std::size_t chunks = (static_cast<std::size_t>(height) + lines_per_chunk - 1) / lines_per_chunk;
  sink.data.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channel_names.size() * 4 +
                    chunks * 16 + 4096);
  Writer writer(sink);
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = &keep_message;  // instead of the default: a print to stderr
  init.user_data = &sink;
  init.write_fn = &write_to_memory;
  writer.check(exr_start_write(&writer.context(), "memory", EXR_WRITE_FILE_DIRECTLY, &init));
  exr_context_t ctxt = writer.context();
  int part = 0;
  writer.check(exr_add_part(ctxt, nullptr, EXR_STORAGE_SCANLINE, &part));
  writer.check(exr_initialize_required_attr_simple(ctxt, part, width, height,
                                                   zip_level > 0 ? EXR_COMPRESSION_ZIP : EXR_COMPRESSION_NONE));
  for (const std::string& name : channel_names) {
    writer.check(exr_add_channel(ctxt, part, name.c_str(), EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1));
  }
  writer.check(exr_write_header(ctxt));

  exr_encode_pipeline_t& pipe = writer.pipe();
  for (int y = 0; y < height;) {
    exr_chunk_info_t chunk;
    writer.check(exr_write_scanline_chunk_info(ctxt, part, y, &chunk));
    const bool first = !writer.encoding();
    if (first) {
      writer.check(exr_encoding_initialize(ctxt, part, &chunk, &pipe));
      writer.encoding() = true;
    } else {
      writer.check(exr_encoding_update(ctxt, part, &chunk, &pipe));
    }
    // The pipeline lists the channels in the file's (sorted) order; each reads its own offset
    // within our pixels.
    const float* first_row = values + static_cast<std::size_t>(chunk.start_y) * static_cast<std::size_t>(width) *
                                          static_cast<std::size_t>(pixel_stride_floats);
    for (int c = 0; c < pipe.channel_count; ++c) {
      exr_coding_channel_info_t& channel = pipe.channels[c];
      std::size_t k = 0;
      while (k < channel_names.size() && channel_names[k] != channel.channel_name) ++k;
      if (k == channel_names.size()) throw Error(fmt::format("cannot encode OpenEXR: unexpected channel '{}'", channel.channel_name));
      channel.user_bytes_per_element = 4;
      channel.user_data_type = EXR_PIXEL_FLOAT;
      channel.user_pixel_stride = static_cast<int32_t>(pixel_stride_bytes);
      channel.user_line_stride = static_cast<int32_t>(line_stride_bytes);
      channel.encode_from_ptr = reinterpret_cast<const std::uint8_t*>(first_row + k);
    }
    if (first) {
      writer.check(exr_encoding_choose_default_routines(ctxt, part, &pipe));
      pipe.convert_and_pack_fn = &pack_floats;
      if (zip_level > 0) {
        pipe.compress_fn = &zip_chunk;
        pipe.encoding_user_data = &zip;
      }
    }
    writer.check(exr_encoding_run(ctxt, part, &pipe));
    y = chunk.start_y + chunk.height;
  }
  writer.finish();
  return std::move(sink.data);
}

}  // namespace quatcam::image::detail

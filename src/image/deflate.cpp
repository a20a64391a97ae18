#include "image/detail/deflate.h"

#include <fmt/format.h>
#include <libdeflate.h>

#include <array>
#include <memory>

#include "base/error.h"

namespace quatcam::image::detail {

libdeflate_compressor* thread_compressor(int level, std::string_view what) {
  struct Free {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
  };
  thread_local std::array<std::unique_ptr<libdeflate_compressor, Free>, 13> by_level;
  auto& c = by_level.at(static_cast<std::size_t>(level));
  if (!c) c.reset(libdeflate_alloc_compressor(level));
  if (!c) throw Error(fmt::format("cannot encode {}: libdeflate could not start at level {} (out of memory)", what, level));
  return c.get();
}

std::uint8_t* scratch(std::vector<std::uint8_t>& buffer, std::size_t bytes) {
  if (buffer.size() < bytes) buffer.resize(bytes);
  return buffer.data();
}

}  // namespace quatcam::image::detail

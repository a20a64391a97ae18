// The GL context's backends (render/context.h) on this machine's real drivers: OSMesa, EGL's
// surfaceless platform and its device platform (Mesa's software device where there is no GPU).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "base/error.h"
#include "render/context.h"
#include "support/expect_error.h"

namespace quatcam::render {
namespace {

using quatcam::test::expect_input_error;
using quatcam::test::expect_throws;
using quatcam::test::kNoSourceLoc;

bool built(Backend backend) {
  const std::vector<Backend> all = built_backends();
  return std::find(all.begin(), all.end(), backend) != all.end();
}

TEST(Backend, NamesParseBackAndOthersAreRefused) {
  for (const Backend b : {Backend::osmesa, Backend::egl, Backend::automatic}) {
    EXPECT_EQ(parse_backend(backend_name(b), "--backend"), b);
  }
  expect_input_error([] { parse_backend("gl", "--backend"); }, kNoSourceLoc,
                     "--backend 'gl': expected osmesa, egl or auto");
  expect_input_error([] { parse_backend("EGL", "QUATCAM_BACKEND"); }, kNoSourceLoc,
                     "QUATCAM_BACKEND 'EGL': expected osmesa, egl or auto");
}

TEST(Backend, OptionBeatsEnvironmentWhichBeatsAuto) {
  EXPECT_EQ(choose_backend(std::string("osmesa"), "egl"), Backend::osmesa);
  EXPECT_EQ(choose_backend(std::nullopt, "egl"), Backend::egl);
  EXPECT_EQ(choose_backend(std::nullopt, ""), Backend::automatic);
  EXPECT_EQ(choose_backend(std::nullopt, nullptr), Backend::automatic);
  expect_input_error([] { choose_backend(std::nullopt, "vulkan"); }, kNoSourceLoc,
                     "QUATCAM_BACKEND 'vulkan'");
}

TEST(Context, AutoTakesOsmesaWhereBuiltElseEgl) {
  ASSERT_FALSE(built_backends().empty());
  const Context context;
  EXPECT_EQ(context.info().backend, built(Backend::osmesa) ? "osmesa" : "egl surfaceless");
}

TEST(Context, EachBuiltBackendGrantsACoreProfile) {
  for (const Backend backend : built_backends()) {
    const Context context(ContextOptions{backend, ""});
    const ContextInfo& info = context.info();
    EXPECT_EQ(info.backend, backend == Backend::osmesa ? "osmesa" : "egl surfaceless");
    EXPECT_GE(info.major * 10 + info.minor, 33) << info.gl_version;
    EXPECT_NE(info.gl_version.find("Core Profile"), std::string::npos) << info.gl_version;
    EXPECT_FALSE(info.gl_vendor.empty());
    EXPECT_GE(info.max_renderbuffer_size, 1024);
    std::cout << info.backend << ": " << info.gl_renderer << ", " << info.gl_version << "\n";
  }
}

TEST(Context, BackendNotBuiltIsRefusedNamingThePackage) {
  if (built(Backend::osmesa) && built(Backend::egl)) GTEST_SKIP() << "both backends are built";
  if (!built(Backend::osmesa)) {
    expect_throws<Error>([] { Context c(ContextOptions{Backend::osmesa, ""}); },
                         "--backend osmesa: this quatcam was built without OSMesa");
  } else {
    expect_throws<Error>([] { Context c(ContextOptions{Backend::egl, ""}); },
                         "--backend egl: this quatcam was built without EGL");
  }
}

TEST(Context, EglDevicesAreListedAndOneCanBePicked) {
  if (!built(Backend::egl)) GTEST_SKIP() << "built without EGL";
  const std::vector<EglDevice> devices = egl_devices();
  // Mesa lists its software device (llvmpipe) on every machine, GPUs besides.
  ASSERT_FALSE(devices.empty());
  for (const EglDevice& d : devices) std::cout << d.index << ": " << d.drm_node << " " << d.extensions << "\n";
  EXPECT_EQ(devices[0].index, 0);
  const Context context(ContextOptions{Backend::egl, "0"});
  EXPECT_EQ(context.info().backend.rfind("egl device 0 (", 0), 0u) << context.info().backend;
  EXPECT_NE(context.info().gl_version.find("Core Profile"), std::string::npos);
  // A device implies EGL under auto.
  const Context automatic(ContextOptions{Backend::automatic, "0"});
  EXPECT_EQ(automatic.info().backend, context.info().backend);
}

TEST(Context, DeviceThatIsNotThereIsRefusedListingTheDevices) {
  if (!built(Backend::egl)) GTEST_SKIP() << "built without EGL";
  const std::string count = std::to_string(egl_devices().size());
  expect_input_error([&] { Context c(ContextOptions{Backend::egl, count}); }, kNoSourceLoc,
                     "--device " + count + ": no such EGL device (expected an index or a DRM node of: 0: ");
  expect_input_error([] { Context c(ContextOptions{Backend::egl, "/dev/dri/renderD999"}); }, kNoSourceLoc,
                     "--device /dev/dri/renderD999: no such EGL device");
}

TEST(Context, DeviceWithOsmesaIsRefused) {
  expect_input_error([] { Context c(ContextOptions{Backend::osmesa, "0"}); }, kNoSourceLoc,
                     "--device 0: devices are EGL's; --backend osmesa renders on the CPU only");
}

}  // namespace
}  // namespace quatcam::render

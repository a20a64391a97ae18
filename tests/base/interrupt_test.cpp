#include "base/interrupt.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/resource.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "base/atomic_file.h"
#include "base/error.h"
#include "support/scratch_dir.h"

namespace quatcam::base {
namespace {

namespace fs = std::filesystem;

// A generous bound on waiting for the signal thread: a test that waits longer fails (exit 3)
// instead of hanging; it says nothing about speed.
constexpr int kSignalWaitMs = 60'000;

std::vector<fs::path> folder_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path().filename());
  return out;
}

// Waits until a deferred stop is asked, or ends the (death test's) process with exit code 3.
void await_stop_request() {
  pollfd fd{interrupt_fd(), POLLIN, 0};
  if (fd.fd < 0 || ::poll(&fd, 1, kSignalWaitMs) != 1) std::_Exit(3);
}

// Death tests re-run the test binary (threadsafe style): install_interrupt_handling starts a
// thread, which a plain fork would not carry into the child.
class InterruptDeathTest : public ::testing::Test {
 protected:
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

TEST(AtomicFileCleanup, RegistersItsTemporaryFileUntilCommitOrDestruction) {
  const fs::path dir = image::scratch_dir();
  const std::vector<fs::path> before = registered_temporary_files();
  {
    AtomicFile committed(dir / "a.png");
    AtomicFile abandoned(dir / "b.png");
    std::vector<fs::path> expected = before;
    expected.push_back(committed.temp_path());
    expected.push_back(abandoned.temp_path());
    EXPECT_EQ(registered_temporary_files(), expected);
    committed.commit();
    expected.erase(expected.end() - 2);
    EXPECT_EQ(registered_temporary_files(), expected);
  }
  EXPECT_EQ(registered_temporary_files(), before);
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"a.png"});
}

TEST(Interrupted, SaysTheSignalByDefault) {
  EXPECT_STREQ(Interrupted(SIGINT).what(), "interrupted by SIGINT");
  EXPECT_EQ(Interrupted(SIGTERM).signal_number(), SIGTERM);
  EXPECT_STREQ(Interrupted(SIGTERM, "stopped after frame 3").what(), "stopped after frame 3");
  EXPECT_EQ(signal_name(SIGTERM), "SIGTERM");
  EXPECT_EQ(signal_name(SIGHUP), fmt::format("signal {}", SIGHUP));
}

TEST(Interrupt, NoStopIsAskedWithoutASignal) {
  const DeferredInterrupts deferred("note");
  EXPECT_EQ(interrupt_signal(), 0);
}

TEST_F(InterruptDeathTest, ASignalRemovesTheTemporaryFilesAndEndsTheProcessByIt) {
  const fs::path dir = image::scratch_dir();
  EXPECT_EXIT(
      {
        install_interrupt_handling();
        AtomicFile half(dir / "frame_0012.png");
        std::fputs("half a frame", half.file());
        std::fflush(half.file());
        AtomicFile done(dir / "poses.json");
        done.commit();
        ::kill(::getpid(), SIGINT);
        for (;;) ::pause();  // the signal thread ends the process
      },
      ::testing::KilledBySignal(SIGINT), "");
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"poses.json"});
}

TEST_F(InterruptDeathTest, DeferredFirstSignalAsksToStopAndTheSecondStopsAtOnce) {
  const fs::path dir = image::scratch_dir();
  EXPECT_EXIT(
      {
        install_interrupt_handling();
        const DeferredInterrupts deferred("the frames on disk are whole");
        AtomicFile half(dir / "frame_0003.png");
        ::kill(::getpid(), SIGTERM);
        await_stop_request();
        if (interrupt_signal() != SIGTERM) std::_Exit(4);
        if (!fs::exists(half.temp_path())) std::_Exit(5);  // asking removes nothing
        ::kill(::getpid(), SIGTERM);
        for (;;) ::pause();
      },
      ::testing::KilledBySignal(SIGTERM),
      "quatcam: interrupted again by SIGTERM: stopped at once; the frames on disk are whole");
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST_F(InterruptDeathTest, AnAskedStopEndsByItsSignalWhereItIsHonoured) {
  EXPECT_EXIT(
      {
        install_interrupt_handling();
        const DeferredInterrupts deferred("note");
        ::kill(::getpid(), SIGINT);
        await_stop_request();
        end_by_signal(interrupt_signal());
      },
      ::testing::KilledBySignal(SIGINT), "");
}

TEST_F(InterruptDeathTest, ASignalIgnoredAtTheStartStaysIgnored) {
  // `quatcam render … &` in a script starts with SIGINT ignored, as `nohup` does with SIGHUP.
  EXPECT_EXIT(
      {
        ::signal(SIGINT, SIG_IGN);
        install_interrupt_handling();
        const DeferredInterrupts deferred("note");
        ::kill(::getpid(), SIGINT);   // discarded
        ::kill(::getpid(), SIGTERM);  // asks to stop
        await_stop_request();
        std::_Exit(interrupt_signal() == SIGTERM ? 0 : 4);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(InterruptDeathTest, AFileSizeLimitFailsTheWriteInsteadOfKillingTheProcess) {
  const fs::path dir = image::scratch_dir();
  EXPECT_EXIT(
      {
        install_interrupt_handling();
        // RLIMIT_FSIZE, as `ulimit -f` sets it: the write fails with EFBIG once SIGXFSZ is ignored.
        rlimit limit{};
        limit.rlim_cur = limit.rlim_max = 1024;
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) std::_Exit(3);
        try {
          write_file_atomic(dir / "big.png", std::string(100'000, 'x'));
        } catch (const Error& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::_Exit(fs::is_empty(dir) ? 7 : 8);
        }
        std::_Exit(9);
      },
      ::testing::ExitedWithCode(7), "cannot write '.*big.png': File too large");
}

}  // namespace
}  // namespace quatcam::base

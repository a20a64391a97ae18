#include "base/interrupt.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <thread>
#include <utility>

#include "base/error.h"

namespace quatcam::base {
namespace {

namespace fs = std::filesystem;

// What the signal thread and the rest of the process share. Never destroyed: the signal thread
// may still run while static objects are destroyed at exit.
struct State {
  std::mutex mutex;  // CleanupLock's; also guards everything below but `requested` and `wake`
  std::vector<fs::path> temps;
  std::vector<pid_t> children;
  std::vector<std::string> at_once_notes;  // one per live DeferredInterrupts, innermost last
  bool installed = false;
  std::atomic<int> requested{0};
  int wake[2] = {-1, -1};  // self-pipe: a byte is written once a stop is asked
};

State& state() {
  static State* const shared = new State;
  return *shared;
}

// Ends the process by `signal_number` without flushing stdio: a stop at once must not wait for
// a stdout that a reader does not empty. The signal is raised while blocked in this thread, so
// it is pending here, then unblocked: its default action ends the process.
[[noreturn]] void die_by(int signal_number) {
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  ::sigaction(signal_number, &fallback, nullptr);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, signal_number);
  ::pthread_sigmask(SIG_BLOCK, &one, nullptr);
  ::raise(signal_number);
  ::pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  std::_Exit(128 + signal_number);  // not reached: the default action of SIGINT/SIGTERM ends us
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno != EINTR) {
      return;  // stderr gone: nothing more to say
    }
  }
}

// Under the lock, never released: kills and reaps the children (before the files go, so that
// none can create a file again), removes the temporary files, says why, and ends the process.
[[noreturn]] void stop_at_once(State& s, int signal_number) {
  for (const pid_t pid : s.children) ::kill(pid, SIGKILL);
  for (const pid_t pid : s.children) {
    int status = 0;
    while (::waitpid(pid, &status, 0) == -1 && errno == EINTR) {
    }
  }
  for (const fs::path& temp : s.temps) ::unlink(temp.c_str());
  if (!s.at_once_notes.empty()) {
    // "\r\033[K" clears a progress line on a terminal first.
    write_all(STDERR_FILENO, fmt::format("{}quatcam: interrupted again by {}: stopped at once; {}\n",
                                         ::isatty(STDERR_FILENO) ? "\r\033[K" : "",
                                         signal_name(signal_number), s.at_once_notes.back()));
  }
  die_by(signal_number);
}

void take_signals(sigset_t signals) {
  State& s = state();
  for (;;) {
    int signal_number = 0;
    if (::sigwait(&signals, &signal_number) != 0) continue;
    std::unique_lock<std::mutex> lock(s.mutex);
    if (!s.at_once_notes.empty() && s.requested.load() == 0) {
      s.requested.store(signal_number);
      const char byte = 1;
      while (::write(s.wake[1], &byte, 1) == -1 && errno == EINTR) {
      }
      continue;
    }
    stop_at_once(s, signal_number);
  }
}

}  // namespace

Interrupted::Interrupted(int signal_number, std::string message)
    : signal_(signal_number),
      message_(message.empty() ? fmt::format("interrupted by {}", signal_name(signal_number)) : std::move(message)) {}

std::string signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return fmt::format("signal {}", signal_number);
}

void install_interrupt_handling() {
  State& s = state();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (s.installed) return;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, nullptr);

  if (::pipe2(s.wake, O_CLOEXEC) != 0) {
    throw Error(fmt::format("cannot set up the handling of Ctrl-C: cannot create a pipe: {}",
                            std::generic_category().message(errno)));
  }
  sigset_t signals;
  sigemptyset(&signals);
  for (const int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction now {};
    ::sigaction(signal_number, nullptr, &now);
    if (now.sa_handler != SIG_IGN) sigaddset(&signals, signal_number);
  }
  ::pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    std::thread(take_signals, signals).detach();
  } catch (const std::system_error& e) {
    ::pthread_sigmask(SIG_UNBLOCK, &signals, nullptr);
    throw Error(fmt::format("cannot set up the handling of Ctrl-C: cannot start a thread: {}", e.what()));
  }
  s.installed = true;
}

DeferredInterrupts::DeferredInterrupts(std::string at_once_note) {
  State& s = state();
  const std::lock_guard<std::mutex> lock(s.mutex);
  s.at_once_notes.push_back(std::move(at_once_note));
}

DeferredInterrupts::~DeferredInterrupts() {
  State& s = state();
  const std::lock_guard<std::mutex> lock(s.mutex);
  s.at_once_notes.pop_back();
}

int interrupt_signal() noexcept { return state().requested.load(); }

int interrupt_fd() noexcept { return state().wake[0]; }

void end_by_signal(int signal_number) {
  std::fflush(stdout);
  std::fflush(stderr);
  die_by(signal_number);
}

CleanupLock::CleanupLock() : lock_(state().mutex) {}

void register_temporary_file(const CleanupLock&, const fs::path& temp) { state().temps.push_back(temp); }

void forget_temporary_file(const CleanupLock&, const fs::path& temp) noexcept {
  std::vector<fs::path>& temps = state().temps;
  const auto found = std::find(temps.begin(), temps.end(), temp);
  if (found != temps.end()) temps.erase(found);
}

void register_child_process(const CleanupLock&, pid_t pid) { state().children.push_back(pid); }

void forget_child_process(const CleanupLock&, pid_t pid) noexcept {
  std::vector<pid_t>& children = state().children;
  children.erase(std::remove(children.begin(), children.end(), pid), children.end());
}

std::vector<fs::path> registered_temporary_files() {
  const CleanupLock held;
  return state().temps;
}

}  // namespace quatcam::base

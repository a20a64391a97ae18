#pragma once
// SIGINT and SIGTERM (Ctrl-C, `kill`): what stops, and what is cleaned up on the way.
//
// A signal handler may run on any thread (Mesa's llvmpipe starts its own) and can neither wait
// for a file that is being created or renamed nor take a lock. So the signals are not handled
// by a handler: install_interrupt_handling() blocks them in every thread and one thread of ours
// takes them with sigwait(), in an ordinary context that may lock. Two ways to stop:
//  - at once (the default, and the second signal of a deferred stop): the registered child
//    processes are killed and reaped, the registered temporary files removed, and the process
//    ends by the signal itself (the shell's $? is 130 for SIGINT, 143 for SIGTERM, and a shell
//    loop that runs quatcam stops too);
//  - deferred (while a DeferredInterrupts lives): the first signal only asks to stop;
//    interrupt_signal() turns non-zero and interrupt_fd() readable, and the work stops at its
//    next check (render: after the current frame), then ends by the signal (end_by_signal).
// Temporary files and children are registered under a CleanupLock, which a stop at once takes
// too: it never runs between a file's creation and its registration, or a rename and its
// forgetting.

#include <sys/types.h>

#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace quatcam::base {

/// Thrown where a deferred stop is honoured; caught by main, which prints "quatcam: " + what()
/// on stderr and calls end_by_signal(signal_number()). Not a quatcam::Error: nothing failed.
class Interrupted : public std::exception {
 public:
  /// `message` defaults to "interrupted by SIGINT" (the signal's name).
  explicit Interrupted(int signal_number, std::string message = {});
  int signal_number() const noexcept { return signal_; }
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  int signal_;
  std::string message_;
};

/// "SIGINT", "SIGTERM", else "signal N".
std::string signal_name(int signal_number);

/// Sets up the process's signals; call once, first thing in main, before any thread starts
/// (threads inherit the blocked mask). Blocks SIGINT and SIGTERM and starts the thread that
/// takes them (see the top of this header); a signal that was ignored when the process started
/// (`nohup`, or SIGINT of a background job `quatcam … &` in a script) stays ignored. Ignores
/// SIGXFSZ, so that a file size limit (`ulimit -f`) makes a write fail with EFBIG, an error that
/// names the file, instead of killing the process with a temporary file left behind.
/// A second call does nothing. Throws quatcam::Error when the thread or the pipe cannot be made.
void install_interrupt_handling();

/// While one lives, the first SIGINT or SIGTERM asks to stop instead of stopping at once; a
/// second one stops at once, printing "quatcam: interrupted again by SIGINT: stopped at once; "
/// + `at_once_note` on stderr. Nests; not copyable.
class DeferredInterrupts {
 public:
  explicit DeferredInterrupts(std::string at_once_note);
  DeferredInterrupts(const DeferredInterrupts&) = delete;
  DeferredInterrupts& operator=(const DeferredInterrupts&) = delete;
  ~DeferredInterrupts();
};

/// The signal that asked to stop (SIGINT or SIGTERM), 0 while none has. Never throws.
int interrupt_signal() noexcept;

/// A file descriptor that becomes readable (and stays so) once a stop is asked, for poll()
/// beside the descriptors a long write waits on; -1 before install_interrupt_handling().
int interrupt_fd() noexcept;

/// Ends the process by `signal_number` (SIGINT, SIGTERM): stdout and stderr are flushed, the
/// signal's default action restored and the signal raised. Never returns.
[[noreturn]] void end_by_signal(int signal_number);

/// Held while a temporary file is created and registered, renamed or removed and forgotten, or
/// a child process started and registered, reaped and forgotten: a stop at once waits for it.
/// Never hold one while waiting for something else (a child's exit, a pipe).
class CleanupLock {
 public:
  CleanupLock();

 private:
  std::unique_lock<std::mutex> lock_;
};

/// Registers a temporary file (one this process created) that a stop at once removes.
void register_temporary_file(const CleanupLock& held, const std::filesystem::path& temp);
/// Forgets it again (after it was renamed to its target or removed). Unknown paths are ignored.
void forget_temporary_file(const CleanupLock& held, const std::filesystem::path& temp) noexcept;
/// Registers a child process that a stop at once kills (SIGKILL) and reaps, before removing the
/// temporary files (so a child cannot create one again).
void register_child_process(const CleanupLock& held, pid_t pid);
/// Forgets it; call before or while reaping it (held lock), never after, lest its pid be reused.
void forget_child_process(const CleanupLock& held, pid_t pid) noexcept;

/// The temporary files registered now, oldest first (for tests and diagnostics).
std::vector<std::filesystem::path> registered_temporary_files();

}  // namespace quatcam::base

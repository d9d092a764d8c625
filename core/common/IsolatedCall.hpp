#pragma once
/// @file
/// @brief A function run in a forked child process with a deadline: a crash or a hang of the
/// function (of a third-party parser, say) ends the child, not the caller.

#include <cstddef>
#include <functional>
#include <string>

#include "common/Result.hpp"

namespace weldcell {

struct IsolatedCallLimits {
  /// The deadline, from the start of the call [s]: then the child is killed (SIGKILL). > 0.
  double seconds = 60.0;
  /// The largest answer the caller accepts [bytes]; a child announcing more is killed.
  std::size_t maxAnswerBytes = 64u << 20;
};

/// @brief How an isolated call ended.
enum class IsolatedEnding {
  Answered,        ///< the job returned: its value or its error is the answer
  TimedOut,        ///< the deadline passed first: the child was killed
  Crashed,         ///< a signal ended the child before its answer was complete
  NoAnswer,        ///< the child exited before its answer was complete
  AnswerTooLarge,  ///< the child announced an answer beyond maxAnswerBytes: it was killed
  NotStarted,      ///< the operating system refused the pipe or the fork, or the limits are invalid
};

struct IsolatedOutcome {
  IsolatedEnding ending = IsolatedEnding::NotStarted;
  /// Answered: what the job returned, its value or its Error (code and message). Otherwise an
  /// Error saying how the call ended: "timed out after 2 s (killed)", "crashed with signal 11
  /// (Segmentation fault)", "exited with status 3 without an answer", ...
  Result<std::string> answer = Error::failed("the isolated call was not started");
  /// Crashed: the signal that ended the child.
  int signal = 0;
  /// NoAnswer: the child's exit status.
  int exitStatus = 0;
};

/// @brief Runs a job in a forked child process with a deadline; the job's answer, a byte string
/// or an Error, comes back through a pipe.
///
/// The child is a copy of the process at the fork in which only the calling thread exists: other
/// threads' locks (of malloc arenas aside, which glibc resets) stay as they were, possibly held
/// forever. So the job should do only what it needs (no logging through handlers other threads
/// use, no GUI, no thread pools); a job that blocks on such a lock is stopped at the deadline. The
/// job must not throw out (an exception becomes its Error). The child leaves with _exit: no
/// destructors of statics, no atexit handlers (so no LeakSanitizer check of the child), no
/// second flush of the parent's stdio buffers. In the child, SIGSEGV, SIGBUS, SIGFPE, SIGILL,
/// SIGABRT and SIGTRAP get their default action (a crash is reported as its signal, even under a
/// sanitizer's handlers). The child is killed when the thread that started the call ends (Linux's
/// parent-death signal, so that no child outlives a parent that was killed or crashed): wait() in
/// the thread that started the call.
///
/// The parent reads the answer with poll() as it comes (a large answer cannot block the child on a
/// full pipe), kills the child at the deadline and reaps it in every case (no zombie is left). A
/// signal interrupting a system call (EINTR) is retried. Several calls may run at once from
/// different threads; a child's pipe is not inherited by programs other threads exec.
class IsolatedCall {
 public:
  using Job = std::function<Result<std::string>()>;

  /// @brief Forks the child, which runs `job`; the deadline counts from here.
  IsolatedCall(const Job& job, const IsolatedCallLimits& limits);
  /// @brief A child not waited for is killed and reaped.
  ~IsolatedCall();
  IsolatedCall(const IsolatedCall&) = delete;
  IsolatedCall& operator=(const IsolatedCall&) = delete;

  /// @brief The child's process id (0 when the call did not start).
  [[nodiscard]] int pid() const { return pid_; }

  /// @brief Reads the answer until the child has answered, ended or reached the deadline; the
  /// child is reaped before this returns. Once: a second call returns the first outcome again.
  IsolatedOutcome wait();

 private:
  void kill();
  void reap(bool untilDeadline);

  int pid_ = 0;
  int fd_ = -1;
  int status_ = 0;
  bool statusKnown_ = false;
  bool reaped_ = true;
  bool killedAtDeadline_ = false;
  double seconds_ = 0.0;
  long long deadlineNs_ = 0;  // steady_clock
  std::size_t maxAnswerBytes_ = 0;
  bool waited_ = false;
  IsolatedOutcome outcome_;
};

/// @brief IsolatedCall(job, limits).wait().
inline IsolatedOutcome runIsolated(const IsolatedCall::Job& job, const IsolatedCallLimits& limits = {}) {
  return IsolatedCall(job, limits).wait();
}

}  // namespace weldcell

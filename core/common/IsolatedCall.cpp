#include "common/IsolatedCall.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>

namespace weldcell {
namespace {

/// The answer on the pipe: kind ('V' value, 'E' error), the error's code, the length, the bytes.
constexpr std::size_t kHeaderBytes = 2 + sizeof(std::uint64_t);
constexpr char kValue = 'V';
constexpr char kError = 'E';
/// Exit status of a child whose answer could not be written.
constexpr int kWriteFailed = 121;
/// Exit status of a child whose parent had ended before it started.
constexpr int kParentGone = 122;
/// How long the parent waits on the pipe before it looks whether the child has ended anyway (a
/// process forked by another thread meanwhile may hold the pipe's write end open) [ms].
constexpr int kSliceMs = 50;

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string seconds(double s) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), s, std::chars_format::general).ptr;
  return std::string(text.data(), end);
}

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The child: default crash actions, the job, its answer on the pipe, _exit.
[[noreturn]] void runChild(const IsolatedCall::Job& job, int readFd, int writeFd, pid_t parent) {
  ::close(readFd);
  // Should the parent end first (killed, crashed), the child ends with it: none spins on orphaned.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kParentGone);
  sigset_t crashes;
  sigemptyset(&crashes);
  for (const int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP}) {
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
    sigaddset(&crashes, s);
  }
  ::pthread_sigmask(SIG_UNBLOCK, &crashes, nullptr);

  Result<std::string> answer = Error::failed("no answer");
  try {
    answer = job();
  } catch (const std::exception& e) {
    answer = Error::failed(std::string("the isolated job threw: ") + e.what());
  } catch (...) {
    answer = Error::failed("the isolated job threw (an unknown exception)");
  }
  const std::string& body = answer.ok() ? answer.value() : answer.error().message;
  std::array<char, kHeaderBytes> header{};
  header[0] = answer.ok() ? kValue : kError;
  header[1] = answer.ok() ? char{0} : static_cast<char>(answer.error().code);
  const std::uint64_t length = body.size();
  std::memcpy(header.data() + 2, &length, sizeof length);
  const bool written = writeAll(writeFd, header.data(), header.size()) && writeAll(writeFd, body.data(), body.size());
  ::_exit(written ? 0 : kWriteFailed);
}

}  // namespace

IsolatedCall::IsolatedCall(const Job& job, const IsolatedCallLimits& limits)
    : seconds_(limits.seconds), maxAnswerBytes_(limits.maxAnswerBytes) {
  if (!(limits.seconds > 0.0) || !std::isfinite(limits.seconds) || limits.seconds > 1e6) {
    outcome_.answer = Error::invalid("isolated call: a deadline of " + seconds(limits.seconds) + " s");
    return;
  }
  if (!job) {
    outcome_.answer = Error::invalid("isolated call: no job");
    return;
  }
  int fds[2] = {-1, -1};
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    outcome_.answer = Error::io(errnoText("isolated call: pipe"));
    return;
  }
  deadlineNs_ = nowNs() + static_cast<long long>(limits.seconds * 1e9);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    outcome_.answer = Error::io(errnoText("isolated call: fork"));
    ::close(fds[0]);
    ::close(fds[1]);
    return;
  }
  if (pid == 0) runChild(job, fds[0], fds[1], parent);
  ::close(fds[1]);
  fd_ = fds[0];
  pid_ = pid;
  reaped_ = false;
  // Non-blocking: the answer is drained as far as it has come, never waited for in read().
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

IsolatedCall::~IsolatedCall() {
  if (!reaped_) {
    kill();
    reap(false);
  }
  if (fd_ >= 0) ::close(fd_);
}

void IsolatedCall::kill() {
  if (!reaped_) ::kill(pid_, SIGKILL);  // only before the reap: the pid is still ours
}

/// Until the child is reaped: without untilDeadline blocking (the child was killed), with it
/// looking every millisecond and killing the child at the deadline.
void IsolatedCall::reap(bool untilDeadline) {
  while (!reaped_) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, untilDeadline ? WNOHANG : 0);
    if (r == pid_) {
      status_ = status;
      statusKnown_ = true;
      reaped_ = true;
    } else if (r < 0) {
      if (errno == EINTR) continue;
      reaped_ = true;  // ECHILD: reaped by the system (SIGCHLD ignored): no status
    } else if (nowNs() >= deadlineNs_) {
      kill();
      killedAtDeadline_ = true;
      untilDeadline = false;
    } else {
      const timespec ms{0, 1'000'000};
      ::nanosleep(&ms, nullptr);
    }
  }
}

IsolatedOutcome IsolatedCall::wait() {
  if (waited_ || pid_ == 0) return outcome_;
  waited_ = true;

  std::string buffer;
  std::size_t expected = 0;  // header and body, once the header is in
  bool ended = false;        // EOF, or the child reaped
  bool timedOut = false;
  bool tooLarge = false;
  std::string failure;
  std::array<char, 64 * 1024> chunk{};

  // Drains what the pipe holds now; false at EOF or on an error (then `failure` says which).
  const auto drain = [&]() -> bool {
    for (;;) {
      const std::size_t want = expected == 0 ? kHeaderBytes - buffer.size() : expected - buffer.size();
      if (want == 0) return true;
      const ssize_t n = ::read(fd_, chunk.data(), std::min(want, chunk.size()));
      if (n == 0) return false;
      if (n < 0) {
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
        failure = errnoText("isolated call: read");
        return false;
      }
      buffer.append(chunk.data(), static_cast<std::size_t>(n));
      if (expected == 0 && buffer.size() == kHeaderBytes) {
        std::uint64_t length = 0;
        std::memcpy(&length, buffer.data() + 2, sizeof length);
        const bool known = (buffer[0] == kValue && buffer[1] == 0) ||
                           (buffer[0] == kError && buffer[1] >= 0 &&
                            buffer[1] <= static_cast<char>(Error::Code::Failed));
        if (!known) {
          failure = "isolated call: the child's answer does not start with an answer's header";
          return false;
        }
        if (length > maxAnswerBytes_) {
          tooLarge = true;
          failure = "announced an answer of " + std::to_string(length) + " bytes, more than the limit of " +
                    std::to_string(maxAnswerBytes_) + " (killed)";
          return false;
        }
        expected = kHeaderBytes + static_cast<std::size_t>(length);
        buffer.reserve(expected);
      }
    }
  };
  const auto complete = [&] { return expected != 0 && buffer.size() == expected; };

  while (!complete() && !ended && failure.empty()) {
    const long long left = deadlineNs_ - nowNs();
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left / 1'000'000 + 1, kSliceMs)));
    if (r < 0) {
      if (errno == EINTR) continue;
      failure = errnoText("isolated call: poll");
    } else if (r == 0) {
      // Ended without closing the pipe for us? Then what it wrote is in the pipe already.
      int status = 0;
      const pid_t w = ::waitpid(pid_, &status, WNOHANG);
      if (w == pid_) {
        status_ = status;
        statusKnown_ = true;
        reaped_ = true;
        (void)drain();
        ended = true;
      }
    } else {
      ended = !drain() && failure.empty();
    }
  }

  const std::string answerSize = " after " + std::to_string(buffer.size() > kHeaderBytes ? buffer.size() - kHeaderBytes : 0) +
                                 (expected != 0 ? " of " + std::to_string(expected - kHeaderBytes) : std::string()) +
                                 " bytes of its answer";
  if (complete()) {
    reap(true);
    outcome_.ending = IsolatedEnding::Answered;
    std::string body = buffer.substr(kHeaderBytes);
    if (buffer[0] == kValue)
      outcome_.answer = std::move(body);
    else
      outcome_.answer = Error{static_cast<Error::Code>(buffer[1]), std::move(body)};
    return outcome_;
  }
  if (timedOut || !failure.empty()) {
    kill();
    reap(false);  // killed: at once
    if (timedOut) {
      outcome_.ending = IsolatedEnding::TimedOut;
      outcome_.answer = Error::failed("timed out after " + seconds(seconds_) + " s (killed)");
    } else {
      outcome_.ending = tooLarge ? IsolatedEnding::AnswerTooLarge : IsolatedEnding::NoAnswer;
      outcome_.answer = Error::failed(failure);
    }
    return outcome_;
  }
  // The pipe closed (or the child was reaped) before the answer was complete.
  reap(true);
  if (killedAtDeadline_) {
    outcome_.ending = IsolatedEnding::TimedOut;  // closed its pipe, then ran into the deadline
    outcome_.answer = Error::failed("timed out after " + seconds(seconds_) + " s (killed)");
  } else if (statusKnown_ && WIFSIGNALED(status_)) {
    outcome_.ending = IsolatedEnding::Crashed;
    outcome_.signal = WTERMSIG(status_);
    const char* name = ::strsignal(outcome_.signal);
    outcome_.answer = Error::failed("crashed with signal " + std::to_string(outcome_.signal) + " (" +
                                    (name != nullptr ? name : "unknown signal") + ")" +
                                    (buffer.empty() ? std::string() : answerSize));
  } else {
    outcome_.ending = IsolatedEnding::NoAnswer;
    outcome_.exitStatus = statusKnown_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
    outcome_.answer = Error::failed(
        (!statusKnown_ ? std::string("ended (its exit status unknown)")
                       : "exited with status " + std::to_string(outcome_.exitStatus)) +
        " without an answer" + (buffer.empty() ? std::string() : answerSize));
  }
  return outcome_;
}

}  // namespace weldcell

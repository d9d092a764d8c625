// IsolatedCall: a job in a forked child with a deadline. Its value or error comes back; a job that
// hangs is killed at the deadline, one that crashes is named by its signal; no child is left.
#include "common/IsolatedCall.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace weldcell {
namespace isolated_call_test {

IsolatedCallLimits within(double seconds) {
  IsolatedCallLimits limits;
  limits.seconds = seconds;
  return limits;
}

/// The child of `pid` is gone: reaped, not a zombie (waitpid knows no such child any more).
void expectReaped(int pid) {
  ASSERT_GT(pid, 0);
  errno = 0;
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1) << "child " << pid << " not reaped";
  EXPECT_EQ(errno, ECHILD);
}

/// No child of this process has ended unreaped.
void expectNoZombie() {
  int status = 0;
  const pid_t p = ::waitpid(-1, &status, WNOHANG);
  EXPECT_LE(p, 0) << "a zombie child " << p << " was left";
}

TEST(IsolatedCall, ReturnsTheJobsBytes) {
  const std::string bytes("answer\0with a NUL", 17);
  IsolatedCall call([&]() -> Result<std::string> { return bytes; }, within(30));
  const int pid = call.pid();
  EXPECT_GT(pid, 0);
  EXPECT_NE(pid, ::getpid());
  const IsolatedOutcome outcome = call.wait();
  EXPECT_EQ(outcome.ending, IsolatedEnding::Answered);
  ASSERT_TRUE(outcome.answer.ok()) << outcome.answer.error().message;
  EXPECT_EQ(outcome.answer.value(), bytes);
  expectReaped(pid);
  // an empty answer is an answer
  const IsolatedOutcome empty = runIsolated([]() -> Result<std::string> { return std::string(); }, within(30));
  EXPECT_EQ(empty.ending, IsolatedEnding::Answered);
  ASSERT_TRUE(empty.answer.ok());
  EXPECT_EQ(empty.answer.value(), "");
  expectNoZombie();
}

TEST(IsolatedCall, CarriesTheJobsErrorCodeAndMessageBack) {
  const IsolatedOutcome outcome =
      runIsolated([]() -> Result<std::string> { return Error::parse("part.step: damaged: entity #12"); }, within(30));
  EXPECT_EQ(outcome.ending, IsolatedEnding::Answered);
  ASSERT_FALSE(outcome.answer.ok());
  EXPECT_EQ(outcome.answer.error().code, Error::Code::ParseError);
  EXPECT_EQ(outcome.answer.error().message, "part.step: damaged: entity #12");

  const IsolatedOutcome thrown =
      runIsolated([]() -> Result<std::string> { throw std::runtime_error("out of range"); }, within(30));
  EXPECT_EQ(thrown.ending, IsolatedEnding::Answered);
  ASSERT_FALSE(thrown.answer.ok());
  EXPECT_EQ(thrown.answer.error().code, Error::Code::Failed);
  EXPECT_NE(thrown.answer.error().message.find("out of range"), std::string::npos) << thrown.answer.error().message;
  expectNoZombie();
}

TEST(IsolatedCall, AnswerOfSeveralMegabytesComesWhole) {
  // Far beyond a pipe's buffer (64 KiB): the child blocks until the parent has read on.
  std::string big(12u << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>((i * 2654435761u) >> 13);
  const IsolatedOutcome outcome = runIsolated([&]() -> Result<std::string> { return big; }, within(60));
  EXPECT_EQ(outcome.ending, IsolatedEnding::Answered);
  ASSERT_TRUE(outcome.answer.ok()) << outcome.answer.error().message;
  EXPECT_EQ(outcome.answer.value().size(), big.size());
  EXPECT_TRUE(outcome.answer.value() == big);
  expectNoZombie();
}

TEST(IsolatedCall, AnswerBeyondTheLimitIsRefused) {
  IsolatedCallLimits limits = within(30);
  limits.maxAnswerBytes = 1000;
  IsolatedCall call([]() -> Result<std::string> { return std::string(5000, 'x'); }, limits);
  const int pid = call.pid();
  const IsolatedOutcome outcome = call.wait();
  EXPECT_EQ(outcome.ending, IsolatedEnding::AnswerTooLarge);
  ASSERT_FALSE(outcome.answer.ok());
  EXPECT_NE(outcome.answer.error().message.find("5000 bytes, more than the limit of 1000"), std::string::npos)
      << outcome.answer.error().message;
  expectReaped(pid);
}

TEST(IsolatedCall, ChildThatNeverAnswersIsKilledAtTheDeadline) {
  IsolatedCall call([]() -> Result<std::string> {
    for (;;) ::pause();
  }, within(0.2));
  const int pid = call.pid();
  const IsolatedOutcome outcome = call.wait();
  EXPECT_EQ(outcome.ending, IsolatedEnding::TimedOut);
  ASSERT_FALSE(outcome.answer.ok());
  EXPECT_EQ(outcome.answer.error().message, "timed out after 0.2 s (killed)");
  expectReaped(pid);
  expectNoZombie();
}

TEST(IsolatedCall, ChildThatCrashesIsNamedByItsSignal) {
  for (const int s : {SIGSEGV, SIGABRT}) {
    SCOPED_TRACE(::strsignal(s));
    IsolatedCall call([s]() -> Result<std::string> {
      if (s == SIGABRT) std::abort();
      ::raise(s);
      return std::string("survived");
    }, within(30));
    const int pid = call.pid();
    const IsolatedOutcome outcome = call.wait();
    EXPECT_EQ(outcome.ending, IsolatedEnding::Crashed);
    EXPECT_EQ(outcome.signal, s);
    ASSERT_FALSE(outcome.answer.ok());
    EXPECT_EQ(outcome.answer.error().message,
              "crashed with signal " + std::to_string(s) + " (" + ::strsignal(s) + ")");
    expectReaped(pid);
  }
  EXPECT_STREQ(::strsignal(SIGSEGV), "Segmentation fault");
  expectNoZombie();
}

TEST(IsolatedCall, ChildThatExitsWithoutAnswerIsReported) {
  const IsolatedOutcome outcome = runIsolated([]() -> Result<std::string> { ::_exit(3); }, within(30));
  EXPECT_EQ(outcome.ending, IsolatedEnding::NoAnswer);
  EXPECT_EQ(outcome.exitStatus, 3);
  ASSERT_FALSE(outcome.answer.ok());
  EXPECT_EQ(outcome.answer.error().message, "exited with status 3 without an answer");
  expectNoZombie();
}

TEST(IsolatedCall, NotWaitedForIsKilledAndReaped) {
  int pid = 0;
  {
    IsolatedCall call([]() -> Result<std::string> {
      for (;;) ::pause();
    }, within(600));
    pid = call.pid();
  }
  expectReaped(pid);
  expectNoZombie();
}

/// The process is gone or a zombie (an orphan's zombie waits for whoever reaps orphans here).
bool ended(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return true;
  const auto close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() || text[close + 2] == 'Z' || text[close + 2] == 'X';
}

TEST(IsolatedCall, ChildEndsWhenItsParentIsKilled) {
  int fds[2] = {-1, -1};
  ASSERT_EQ(::pipe(fds), 0);
  // The child starts a call of its own (a grandchild that never answers), tells us its pid and is killed.
  const IsolatedOutcome outcome = runIsolated([&]() -> Result<std::string> {
    IsolatedCall inner([]() -> Result<std::string> {
      for (;;) ::pause();
    }, within(600));
    const int pid = inner.pid();
    if (::write(fds[1], &pid, sizeof pid) != static_cast<ssize_t>(sizeof pid)) ::_exit(9);
    ::raise(SIGKILL);
    return std::string();
  }, within(30));
  EXPECT_EQ(outcome.ending, IsolatedEnding::Crashed);
  EXPECT_EQ(outcome.signal, SIGKILL);
  int grandchild = 0;
  ASSERT_EQ(::read(fds[0], &grandchild, sizeof grandchild), static_cast<ssize_t>(sizeof grandchild));
  ::close(fds[0]);
  ::close(fds[1]);
  ASSERT_GT(grandchild, 0);
  bool gone = false;
  for (int i = 0; i < 1000 && !gone; ++i) {  // at most 10 s
    gone = ended(grandchild);
    if (!gone) ::usleep(10'000);
  }
  EXPECT_TRUE(gone) << "the grandchild " << grandchild << " outlived its killed parent";
  if (!gone) ::kill(grandchild, SIGKILL);
  expectNoZombie();
}

TEST(IsolatedCall, TheParentsUnflushedOutputIsNotWrittenByTheChild) {
  ::testing::internal::CaptureStdout();
  std::fputs("once", stdout);  // in stdout's buffer at the fork
  const IsolatedOutcome outcome = runIsolated([]() -> Result<std::string> { return std::string("ok"); }, within(30));
  std::fflush(stdout);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "once");
  EXPECT_EQ(outcome.ending, IsolatedEnding::Answered);
}

extern "C" void countAlarm(int) {}

TEST(IsolatedCall, SignalsInterruptingTheWaitAreRetried) {
  struct sigaction action {};
  struct sigaction previous {};
  action.sa_handler = countAlarm;  // no SA_RESTART: poll and waitpid return EINTR
  sigemptyset(&action.sa_mask);
  ASSERT_EQ(::sigaction(SIGALRM, &action, &previous), 0);
  itimerval every5ms{{0, 5000}, {0, 5000}};
  ASSERT_EQ(::setitimer(ITIMER_REAL, &every5ms, nullptr), 0);  // not inherited by the child
  const IsolatedOutcome outcome = runIsolated([]() -> Result<std::string> {
    ::usleep(200'000);
    return std::string("after the alarms");
  }, within(30));
  itimerval off{};
  ::setitimer(ITIMER_REAL, &off, nullptr);
  ::sigaction(SIGALRM, &previous, nullptr);
  EXPECT_EQ(outcome.ending, IsolatedEnding::Answered);
  ASSERT_TRUE(outcome.answer.ok()) << outcome.answer.error().message;
  EXPECT_EQ(outcome.answer.value(), "after the alarms");
  expectNoZombie();
}

TEST(IsolatedCall, CallsFromSeveralThreadsAtOnce) {
  std::vector<std::string> answers(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < answers.size(); ++t)
    threads.emplace_back([&answers, t] {
      const auto outcome = runIsolated([t]() -> Result<std::string> {
        ::usleep(50'000);
        return std::string(100'000 + t, static_cast<char>('a' + t));
      }, within(60));
      answers[t] = outcome.answer.ok() ? outcome.answer.value() : outcome.answer.error().message;
    });
  for (auto& t : threads) t.join();
  for (std::size_t t = 0; t < answers.size(); ++t)
    EXPECT_EQ(answers[t], std::string(100'000 + t, static_cast<char>('a' + t))) << t;
  expectNoZombie();
}

TEST(IsolatedCall, InvalidLimitsAreRefusedWithoutAFork) {
  for (const double s : {0.0, -1.0, std::nan("")}) {
    IsolatedCall call([]() -> Result<std::string> { return std::string(); }, within(s));
    EXPECT_EQ(call.pid(), 0);
    const IsolatedOutcome outcome = call.wait();
    EXPECT_EQ(outcome.ending, IsolatedEnding::NotStarted);
    ASSERT_FALSE(outcome.answer.ok());
    EXPECT_EQ(outcome.answer.error().code, Error::Code::InvalidArgument);
  }
}

}  // namespace isolated_call_test
}  // namespace weldcell

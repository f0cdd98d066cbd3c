// A crash, hang or failure in the child is an Error in the parent, which carries on.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <thread>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_child_process.h"
#include "tests/support/expect_error.h"

namespace likeness::speech {
namespace {

using namespace std::chrono_literals;

// The message of the Error that running `work` in a child must end in ("" and a failure if none).
std::string error_of(const std::function<void(int)>& work, ChildLimits limits = {}) {
  return likeness::test::error_message([&] { run_in_child(work, limits, "test child"); }, "test child");
}

TEST(EspeakChildProcess, ReturnsWhatTheChildWrote) {
  const std::string big(3u << 20, 'x');  // more than a pipe holds: the parent reads as it comes
  const std::string answer = run_in_child([&](int fd) { write_all(fd, "head:") && write_all(fd, big); }, {}, "test child");
  EXPECT_EQ(answer, "head:" + big);
  EXPECT_EQ(run_in_child([](int) {}, {}, "test child"), "");
}

TEST(EspeakChildProcess, ChildStateDoesNotReachTheParent) {
  int value = 1;
  run_in_child([&](int) { value = 2; }, {}, "test child");
  EXPECT_EQ(value, 1);
}

TEST(EspeakChildProcess, CrashIsAnErrorNamingTheSignal) {
  const std::string killed = error_of([](int fd) {
    write_all(fd, "partial");
    raise(SIGKILL);
  });
  EXPECT_NE(killed.find("test child: crashed (signal 9, Killed)"), std::string::npos) << killed;
  const std::string abort = error_of([](int) { std::abort(); });
  EXPECT_NE(abort.find("test child: crashed (signal 6"), std::string::npos) << abort;
  // A segmentation fault: a plain signal, or under AddressSanitizer its report and an exit (or an
  // abort with abort_on_error). Either way an Error, and this process carries on.
  const std::string segv = error_of([](int) {
    volatile int* null = nullptr;
    *null = 1;
  });
  EXPECT_TRUE(segv.find("test child: crashed (signal") == 0 || segv.find("test child: exited with status") == 0) << segv;
}

TEST(EspeakChildProcess, HangIsKilledAtTheTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const std::string e = error_of([](int) { std::this_thread::sleep_for(60s); }, {300ms});
  EXPECT_NE(e.find("did not finish within 300 ms"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  // Also a child that closed its pipe and then hangs.
  const std::string closed = error_of([](int fd) {
    close(fd);
    std::this_thread::sleep_for(60s);
  }, {300ms});
  EXPECT_NE(closed.find("did not finish"), std::string::npos) << closed;
}

TEST(EspeakChildProcess, ThrowAndExitStatusAreErrors) {
  EXPECT_NE(error_of([](int) { throw std::runtime_error("x"); }).find("exited with status 1"), std::string::npos);
  EXPECT_NE(error_of([](int) { _exit(3); }).find("exited with status 3"), std::string::npos);
}

TEST(EspeakChildProcess, OversizedAnswerIsRefused) {
  ChildLimits limits;
  limits.max_answer_bytes = 1000;
  const std::string e = error_of([](int fd) { write_all(fd, std::string(100000, 'y')); }, limits);
  EXPECT_NE(e.find("answer larger than 1000 bytes"), std::string::npos) << e;
}

TEST(EspeakChildProcess, ManyCallsLeaveNoChildren) {
  for (int k = 0; k < 20; ++k) EXPECT_EQ(run_in_child([](int fd) { write_all(fd, "ok"); }, {}, "test child"), "ok");
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(error_of([](int) { raise(SIGKILL); }).empty());
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);  // nothing left to reap: ECHILD
}

}  // namespace
}  // namespace likeness::speech

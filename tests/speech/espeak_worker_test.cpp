// A worker child serves many calls from one process; a crash, hang or exit is an Error naming
// the cause and ends that worker only. The synthesizer keeps one worker across calls, replaces one
// that died, and its answers do not depend on what the worker said before.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_child_process.h"
#include "avatar/speech/espeak_synthesizer.h"

namespace likeness::speech {
namespace {

using namespace std::chrono_literals;

// Answers "<n>:<request>", n counting the calls this child has served; "die" raises SIGKILL,
// "hang" sleeps, "quit" returns (the child exits 0), "throw" throws, "big" answers 100 kB.
void test_serve(WorkerChannel& channel) {
  int served = 0;
  while (const auto request = channel.next()) {
    if (*request == "die") raise(SIGKILL);
    if (*request == "hang") std::this_thread::sleep_for(60s);
    if (*request == "quit") return;
    if (*request == "throw") throw std::runtime_error("x");
    if (*request == "big") {
      channel.answer(std::string(100000, 'y'));
      continue;
    }
    channel.answer(std::to_string(++served) + ":" + *request);
  }
}

std::string error_of(ChildWorker& worker, const std::string& request, const std::string& what = {}) {
  try {
    worker.call(request, what);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A reaped child no longer exists: kill(pid, 0) fails with ESRCH.
bool gone(pid_t pid) { return kill(pid, 0) == -1 && errno == ESRCH; }

// This process's children, from /proc (every thread's list: a child belongs to the thread that
// forked it).
std::set<pid_t> children() {
  std::set<pid_t> out;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(task.path() / "children");
    for (pid_t pid; in >> pid;) out.insert(pid);
  }
  return out;
}

TEST(ChildWorker, ServesManyCallsFromOneChild) {
  int value = 1;
  ChildWorker worker([&value](WorkerChannel& c) { value = 2; test_serve(c); }, {}, "test worker");
  const pid_t pid = worker.pid();
  EXPECT_EQ(worker.call("a"), "1:a");
  EXPECT_EQ(worker.call("b"), "2:b");  // the same child: its count goes on
  const std::string big(3u << 20, 'x');  // more than a socket buffer holds, both ways
  EXPECT_EQ(worker.call(big), "3:" + big);
  EXPECT_EQ(worker.call(""), "4:");
  EXPECT_EQ(worker.pid(), pid);
  EXPECT_TRUE(worker.alive());
  EXPECT_EQ(value, 1);  // the child's writes stay in the child
}

TEST(ChildWorker, CrashIsAnErrorNamingTheSignalAndEndsTheWorker) {
  ChildWorker worker(test_serve, {}, "test worker");
  const pid_t pid = worker.pid();
  EXPECT_EQ(worker.call("a"), "1:a");
  const std::string e = error_of(worker, "die", "test worker on \"die\"");
  EXPECT_EQ(e, "test worker on \"die\": crashed (signal 9, Killed)");
  EXPECT_FALSE(worker.alive());
  EXPECT_TRUE(gone(pid));
  const std::string after = error_of(worker, "a");
  EXPECT_NE(after.find("test worker: the child process has ended"), std::string::npos) << after;
}

TEST(ChildWorker, HangIsKilledAtTheTimeout) {
  ChildWorker worker(test_serve, {300ms}, "test worker");
  const pid_t pid = worker.pid();
  EXPECT_EQ(worker.call("a"), "1:a");
  const auto start = std::chrono::steady_clock::now();
  const std::string e = error_of(worker, "hang");
  EXPECT_NE(e.find("test worker: did not finish within 300 ms (killed)"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  EXPECT_FALSE(worker.alive());
  EXPECT_TRUE(gone(pid));
}

TEST(ChildWorker, ExitAndThrowAreErrors) {
  ChildWorker quits(test_serve, {}, "test worker");
  EXPECT_EQ(error_of(quits, "quit"), "test worker: exited with status 0 without answering");
  ChildWorker throws(test_serve, {}, "test worker");
  EXPECT_EQ(error_of(throws, "throw"), "test worker: exited with status 1");
  ChildWorker returns([](WorkerChannel&) {}, {}, "test worker");  // ends before any request
  const std::string e = error_of(returns, "a");
  EXPECT_EQ(e, "test worker: exited with status 0 without answering");
}

TEST(ChildWorker, OversizedAnswerIsRefused) {
  ChildLimits limits;
  limits.max_answer_bytes = 1000;
  ChildWorker worker(test_serve, limits, "test worker");
  EXPECT_EQ(error_of(worker, "big"), "test worker: answer larger than 1000 bytes");
  EXPECT_FALSE(worker.alive());
}

TEST(ChildWorker, EndedWhileIdleIsNoticed) {
  ChildWorker worker(test_serve, {}, "test worker");
  EXPECT_EQ(worker.call("a"), "1:a");
  EXPECT_FALSE(worker.ended_while_idle());
  kill(worker.pid(), SIGKILL);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  bool ended = false;
  while (!(ended = worker.ended_while_idle()) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(1ms);
  EXPECT_TRUE(ended);
  EXPECT_FALSE(worker.alive());
}

TEST(ChildWorker, DestructionLeavesNoChildren) {
  std::vector<pid_t> pids;
  {
    std::vector<std::unique_ptr<ChildWorker>> workers;
    for (int k = 0; k < 10; ++k) {
      workers.push_back(std::make_unique<ChildWorker>(test_serve, ChildLimits{}, "test worker"));
      EXPECT_EQ(workers.back()->call("a"), "1:a");
      pids.push_back(workers.back()->pid());
    }
    EXPECT_FALSE(error_of(*workers[3], "die").empty());
  }
  for (pid_t pid : pids) {
    EXPECT_TRUE(gone(pid)) << pid;
    EXPECT_EQ(waitpid(pid, nullptr, WNOHANG), -1) << pid;  // reaped already: ECHILD
  }
}

// Forks a stand-in parent that starts a worker, has it serve "a", then (when `busy_with` is not
// empty) sends that request from another thread, and dies without ending the worker. Returns the
// worker's wait status, which this process (the subreaper that adopts the orphan) collects
// within `patience`; -1 if the worker was still running then (it is killed).
int status_of_orphaned_worker(const std::string& busy_with, std::chrono::milliseconds timeout,
                              std::chrono::milliseconds patience) {
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  int fds[2];
  if (pipe(fds) != 0) return -2;
  const pid_t parent = fork();
  if (parent == 0) {
    close(fds[0]);
    auto* worker = new ChildWorker(test_serve, {timeout}, "test worker");  // never ended: the parent dies
    worker->call("a");
    const pid_t pid = worker->pid();
    if (!busy_with.empty()) {
      std::thread([worker, busy_with] { worker->call(busy_with); }).detach();
      std::this_thread::sleep_for(100ms);  // the request is in the worker's hands
    }
    (void)!write(fds[1], &pid, sizeof pid);
    _exit(0);
  }
  close(fds[1]);
  pid_t worker = 0;
  const bool got = read(fds[0], &worker, sizeof worker) == sizeof worker;
  close(fds[0]);
  waitpid(parent, nullptr, 0);
  if (!got) return -2;
  const auto deadline = std::chrono::steady_clock::now() + patience;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(worker, &status, WNOHANG) == worker) return status;
    std::this_thread::sleep_for(5ms);
  }
  kill(worker, SIGKILL);
  waitpid(worker, nullptr, 0);
  return -1;
}

TEST(ChildWorker, AnIdleWorkerEndsWhenItsParentDies) {
  // The closed socket is end-of-file for the waiting worker: it returns and exits 0, at once.
  const int status = status_of_orphaned_worker("", 30s, 5000ms);
  ASSERT_NE(status, -1) << "the worker outlived its parent";
  ASSERT_NE(status, -2) << "the stand-in parent failed";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

TEST(ChildWorker, ABusyWorkerEndsByItsWatchdogWhenItsParentDies) {
  // "hang" sleeps 60 s; with nobody left to kill it, the alarm (timeout rounded up + 1 s) does.
  const auto start = std::chrono::steady_clock::now();
  const int status = status_of_orphaned_worker("hang", 300ms, 10000ms);
  ASSERT_NE(status, -1) << "the hung worker outlived its parent by 10 s";
  ASSERT_NE(status, -2) << "the stand-in parent failed";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) << status;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

std::string labels(const SynthesizedSpeech& s) {
  std::string out;
  for (const auto& p : s.timing.phones) out += p.phone + std::to_string(p.stress) + " ";
  return out;
}

TEST(EspeakWorker, OneWorkerServesEveryCall) {
  const std::set<pid_t> before = children();
  std::set<pid_t> workers;
  {
    const EspeakSynthesizer synthesizer;
    for (int k = 0; k < 4; ++k) {
      ASSERT_FALSE(synthesizer.synthesize("Hello number " + std::to_string(k) + ".").timing.phones.empty());
      std::set<pid_t> now = children();
      for (pid_t pid : before) now.erase(pid);
      workers.insert(now.begin(), now.end());
      EXPECT_EQ(now.size(), 1u) << "call " << k;
    }
  }
  EXPECT_EQ(workers.size(), 1u) << "every call should have been served by the constructor's worker";
  for (pid_t pid : workers) EXPECT_TRUE(gone(pid)) << "the synthesizer's destructor should end its worker";
}

TEST(EspeakWorker, AnswersDoNotDependOnEarlierCalls) {
  // The worker's eSpeak has said other things before; a fresh synthesizer has not.
  const EspeakSynthesizer used;
  const std::string a = "Bin blue at F two now.", b = "Peter picked 42 peppers, didn't he?";
  const SynthesizedSpeech first = used.synthesize(a);
  used.synthesize(b);
  used.synthesize(std::string(600, 'a') + ". " + b);  // a long call, over two pieces
  const SynthesizedSpeech again = used.synthesize(a);
  const SynthesizedSpeech fresh = EspeakSynthesizer().synthesize(a);
  EXPECT_EQ(again.audio, first.audio);
  EXPECT_EQ(labels(again), labels(first));
  EXPECT_EQ(fresh.audio, first.audio);
  EXPECT_EQ(labels(fresh), labels(first));
  EXPECT_NE(used.synthesize(b).audio, first.audio);  // negative control: other text, other audio
}

TEST(EspeakWorker, AWorkerKilledWhileIdleIsReplaced) {
  const std::set<pid_t> before = children();
  const EspeakSynthesizer synthesizer;
  const SynthesizedSpeech first = synthesizer.synthesize("Hello world.");
  std::set<pid_t> now = children();
  for (pid_t pid : before) now.erase(pid);
  ASSERT_EQ(now.size(), 1u);
  const pid_t victim = *now.begin();
  kill(victim, SIGKILL);  // as the out-of-memory killer or an operator would
  // Wait until it can be reaped, without reaping it (WNOWAIT), so the next call finds it ended.
  // (Its /proc state shows Z a little earlier under AddressSanitizer, whose threads die after.)
  for (int k = 0; k < 10000; ++k) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(victim), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == victim) break;
    std::this_thread::sleep_for(1ms);
  }
  const SynthesizedSpeech second = synthesizer.synthesize("Hello world.");
  EXPECT_EQ(second.audio, first.audio);
  EXPECT_TRUE(gone(victim));
}

TEST(EspeakWorker, AHungCallEndsOnlyItsGrandchild) {
  EspeakOptions options;
  options.timeout = 1ms;  // no real sentence is said that fast: the grandchild is killed
  const std::set<pid_t> before = children();
  const EspeakSynthesizer synthesizer(options);  // the voice check runs in the worker itself
  std::set<pid_t> workers = children();
  for (pid_t pid : before) workers.erase(pid);
  ASSERT_EQ(workers.size(), 1u);
  std::string text;
  for (int k = 0; k < 20; ++k) text += "Sentence " + std::to_string(k) + " is about a photograph. ";
  for (int call = 0; call < 2; ++call) {
    try {
      synthesizer.synthesize(text);
      ADD_FAILURE() << "call " << call << " finished within 1 ms";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("eSpeak NG (voice en-us) on \"Sentence 0 is about", 0), 0u) << message;
      EXPECT_NE(message.find("did not finish within 1 ms (killed)"), std::string::npos) << message;
    }
    std::set<pid_t> now = children();
    for (pid_t pid : before) now.erase(pid);
    EXPECT_EQ(now, workers) << "call " << call << ": the worker should have outlived its grandchild";
  }
}

}  // namespace
}  // namespace likeness::speech

// A worker child serves many calls from one process; a crash, hang or exit is an Error naming
// the cause and ends that worker only. The synthesizer keeps one worker across calls, replaces one
// that died, and its answers do not depend on what the worker said before.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_child_process.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "tests/support/expect_error.h"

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

// The message of the Error the call must end with (a test failure, and "", when it does not).
std::string error_of(ChildWorker& worker, const std::string& request, const std::string& what = {}) {
  return likeness::test::error_message([&] { worker.call(request, what); }, "call(\"" + request + "\")");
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

// "R", "S", "Z"... from /proc (empty when the process does not exist).
std::string process_state(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_field, name, state;
  stat >> pid_field >> name >> state;
  return state;
}

struct Orphaning {
  std::string busy_with;  // a request sent from another thread just before the parent dies
  std::chrono::milliseconds timeout{30000};
  bool block_sigalrm = false;    // the forking thread blocks SIGALRM, as SDL's threads do
  bool slow_start = false;       // serve sleeps before its first next(), as a hung start would
};

// Forks a stand-in parent that starts a worker, has it serve "a" (unless slow_start), optionally
// sends one more request from another thread, and dies without ending the worker. Returns the
// worker's wait status, which this process (the subreaper that adopts the orphan) collects
// within `patience`; -1 if the worker was still running then (it is killed), -2 if the stand-in
// failed.
int status_of_orphaned_worker(const Orphaning& how, std::chrono::milliseconds patience) {
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  int fds[2];
  if (pipe(fds) != 0) return -2;
  const pid_t parent = fork();
  if (parent == 0) {
    close(fds[0]);
    if (how.block_sigalrm) {
      sigset_t alrm;
      sigemptyset(&alrm);
      sigaddset(&alrm, SIGALRM);
      pthread_sigmask(SIG_BLOCK, &alrm, nullptr);
    }
    const ChildWorker::Serve serve = how.slow_start ? ChildWorker::Serve([](WorkerChannel& c) {
      std::this_thread::sleep_for(60s);
      test_serve(c);
    })
                                                    : ChildWorker::Serve(test_serve);
    auto* worker = new ChildWorker(serve, {how.timeout}, "test worker");  // never ended: the parent dies
    if (!how.slow_start) worker->call("a");
    // A slow start answers nothing to wait for: wait until the worker sleeps in serve, past its
    // start-up check that its parent is still there (a parent already gone ends it with status 1).
    for (int k = 0; how.slow_start && k < 5000 && process_state(worker->pid()) != "S"; ++k)
      std::this_thread::sleep_for(1ms);
    const pid_t pid = worker->pid();
    if (!how.busy_with.empty()) {
      std::thread([worker, request = how.busy_with] { worker->call(request); }).detach();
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
  const auto collect = [&]() -> int {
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
  };
  const int status = collect();
  prctl(PR_SET_CHILD_SUBREAPER, 0);  // the adopted worker is reaped; later tests adopt nothing
  return status;
}

TEST(ChildWorker, AnIdleWorkerEndsWhenItsParentDies) {
  // The closed socket is end-of-file for the waiting worker: it returns and exits 0, at once.
  const int status = status_of_orphaned_worker({}, 5000ms);
  ASSERT_NE(status, -1) << "the worker outlived its parent";
  ASSERT_NE(status, -2) << "the stand-in parent failed";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

TEST(ChildWorker, ABusyWorkerEndsByItsWatchdogWhenItsParentDies) {
  // "hang" sleeps 60 s; with nobody left to kill it, the alarm (timeout rounded up + 1 s) does:
  // also when the forking thread blocked SIGALRM, and when the hang is in serve's own start.
  const std::vector<std::pair<std::string, Orphaning>> cases = {
      {"busy", {"hang", 300ms, false, false}},
      {"busy, forked by a thread blocking SIGALRM", {"hang", 300ms, true, false}},
      {"hung before its first request", {"", 300ms, false, true}},
  };
  for (const auto& [name, how] : cases) {
    const auto start = std::chrono::steady_clock::now();
    const int status = status_of_orphaned_worker(how, 10000ms);
    ASSERT_NE(status, -1) << name << ": the hung worker outlived its parent by 10 s";
    ASSERT_NE(status, -2) << name << ": the stand-in parent failed";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) << name << ": " << status;
    EXPECT_LT(std::chrono::steady_clock::now() - start, 5s) << name;
  }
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

// These tests that end workers allow one worker (max_workers = 1): a place not freed when its
// worker ends would leave the next call waiting for ever (and ctest's timeout would fail it).
TEST(EspeakWorker, AWorkerIsReplacedAfterItsCalls) {
  EspeakOptions options;
  options.calls_per_worker = 3;  // the constructor's check is the first call
  options.max_workers = 1;
  const std::set<pid_t> before = children();
  std::vector<pid_t> served_by;
  {
    const EspeakSynthesizer synthesizer(options);
    for (int k = 0; k < 5; ++k) {
      std::set<pid_t> now = children();
      for (pid_t pid : before) now.erase(pid);
      served_by.push_back(now.size() == 1 ? *now.begin() : -1);
      ASSERT_FALSE(synthesizer.synthesize("Hello world.").timing.phones.empty());
    }
  }
  // Calls 1-3 (check, 0, 1) on the first worker, 4-6 (2, 3, 4) on the second; the worker that
  // served its third call is ended, not kept idle.
  ASSERT_EQ(served_by.size(), 5u);
  EXPECT_NE(served_by[0], -1);
  EXPECT_EQ(served_by[1], served_by[0]);
  EXPECT_EQ(served_by[2], -1) << "after three calls the first worker should be gone and none idle";
  EXPECT_TRUE(gone(served_by[0]));
  EXPECT_NE(served_by[3], -1);
  EXPECT_NE(served_by[3], served_by[0]);
  EXPECT_EQ(served_by[4], served_by[3]);
  EXPECT_ERROR_CONTAINS(EspeakSynthesizer(EspeakOptions{.calls_per_worker = 0}), "calls per worker must be at least 1");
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

// This process's children that were not there before (another test's synthesizer may be alive).
std::set<pid_t> new_children(const std::set<pid_t>& before) {
  std::set<pid_t> now = children();
  for (pid_t pid : before) now.erase(pid);
  return now;
}

TEST(EspeakWorker, AWorkerKilledWhileIdleIsReplaced) {
  const std::set<pid_t> before = children();
  const EspeakSynthesizer synthesizer(EspeakOptions{.max_workers = 1});
  const SynthesizedSpeech first = synthesizer.synthesize("Hello world.");
  for (int round = 0; round < 3; ++round) {
    const std::set<pid_t> workers = new_children(before);
    ASSERT_EQ(workers.size(), 1u);
    const pid_t victim = *workers.begin();
    // As the out-of-memory killer or an operator would, right before the call: the dying
    // worker cannot be reaped yet (ended_while_idle misses it), so the call itself sees it end,
    // and tries once more on a new worker.
    kill(victim, SIGKILL);
    const SynthesizedSpeech again = synthesizer.synthesize("Hello world.");
    EXPECT_EQ(again.audio, first.audio) << round;
    EXPECT_TRUE(gone(victim)) << round;
  }
}

TEST(EspeakWorker, AStoppedWorkerIsKilledAtTheBackstopAndNamesTheText) {
  EspeakOptions options;
  options.timeout = 200ms;
  options.max_workers = 1;
  const std::set<pid_t> before = children();
  const EspeakSynthesizer synthesizer(options);
  const std::set<pid_t> workers = new_children(before);
  ASSERT_EQ(workers.size(), 1u);
  const pid_t stopped = *workers.begin();
  kill(stopped, SIGSTOP);  // alive but never answering: the worker's own deadline cannot help
  const std::string message = likeness::test::error_message([&] { synthesizer.synthesize("Hello world."); });
  EXPECT_EQ(message, "eSpeak NG (voice en-us) on \"Hello world.\": the worker process: did not finish within 5200 ms (killed)");
  EXPECT_TRUE(gone(stopped));
  EXPECT_FALSE(synthesizer.synthesize("Hello world.").timing.phones.empty());  // a new worker
}

TEST(EspeakWorker, WorksWhenTheCallerIgnoresSigchld) {
  // A worker inherits the caller's dispositions; an ignored SIGCHLD would make its waitpid on
  // the grandchild fail ("lost the child process").
  struct sigaction ignore {}, saved{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGCHLD, &ignore, &saved);
  std::string failure;
  try {
    const EspeakSynthesizer synthesizer;
    for (int k = 0; k < 2; ++k)
      if (synthesizer.synthesize("Hello world.").timing.phones.empty()) failure = "no phones";
  } catch (const Error& e) {
    failure = e.what();
  }
  sigaction(SIGCHLD, &saved, nullptr);
  EXPECT_EQ(failure, "");
}

TEST(EspeakWorker, AMovedFromSynthesizerIsAClearError) {
  EspeakSynthesizer a;
  const EspeakSynthesizer b = std::move(a);
  EXPECT_FALSE(b.synthesize("Hi.").timing.phones.empty());
  EXPECT_ERROR_CONTAINS(a.synthesize("Hi."), "was moved from");  // NOLINT(bugprone-use-after-move): the point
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
    const std::string message =
        likeness::test::error_message([&] { synthesizer.synthesize(text); }, "a call of 1 ms at most");
    EXPECT_EQ(message.rfind("eSpeak NG (voice en-us) on \"Sentence 0 is about", 0), 0u) << message;
    EXPECT_NE(message.find("did not finish within 1 ms (killed)"), std::string::npos) << message;
    std::set<pid_t> now = children();
    for (pid_t pid : before) now.erase(pid);
    EXPECT_EQ(now, workers) << "call " << call << ": the worker should have outlived its grandchild";
  }
}

}  // namespace
}  // namespace likeness::speech

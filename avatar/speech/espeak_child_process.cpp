#include "avatar/speech/espeak_child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <thread>

#include "avatar/common/error.h"

namespace likeness::speech {
namespace {

using Clock = std::chrono::steady_clock;

// How a child ends when its parent goes away while it is busy.
enum class Orphan {
  kDieWithForkingThread,  // PR_SET_PDEATHSIG: fires when the thread that forked ends, which is
                          // right for a child that lives for one call of that thread
  kWatchdog,              // the worker's alarm (WorkerChannel): it outlives the forking thread
};

[[noreturn]] void child_main(int fd, pid_t parent, Orphan orphan, const std::function<void(int)>& work) {
  if (orphan == Orphan::kDieWithForkingThread) prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);  // the parent died before prctl took effect
  // Drop the descriptors inherited from the parent, above all the write ends of other calls'
  // pipes (a fork from another thread copies them): their readers see end-of-file only once
  // every copy is closed.
  if (fd > 3) close_range(3, static_cast<unsigned>(fd) - 1, 0);
  close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  // Default dispositions and nothing blocked, whatever the forking thread had: SIGALRM is the
  // worker's watchdog (SDL's threads, for one, block it), SIGCHLD must not be ignored or waitpid
  // on a grandchild fails, SIGPIPE ends a child whose parent is gone.
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGALRM, SIGCHLD}) signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  int status = 0;
  try {
    work(fd);
  } catch (...) {
    status = 1;
  }
  close(fd);
  _exit(status);
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    return "crashed (signal " + std::to_string(sig) + ", " + (name ? name : "unknown") + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "stopped (wait status " + std::to_string(status) + ")";
}

// Kills and reaps the child; used on every early way out of the parent.
void kill_and_reap(pid_t pid) {
  kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

// Forks; the child runs work on fds[1] (child_main) and never returns, the parent keeps fds[0]
// and gets the child's pid. Closes both ends and throws likeness::Error naming `name` when the
// fork fails.
pid_t start_child(const int (&fds)[2], const std::string& name, Orphan orphan, const std::function<void(int)>& work) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    close(fds[0]);
    close(fds[1]);
    throw Error(name + ": cannot start a child process (" + std::strerror(err) + ")");
  }
  if (pid == 0) {
    close(fds[0]);
    child_main(fds[1], parent, orphan, work);
  }
  close(fds[1]);
  return pid;
}

enum class Wait { kReady, kTimedOut, kFailed };  // kFailed leaves poll's errno

// Waits until fd is ready for `events` or the deadline passes, across EINTR.
Wait wait_for(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Wait::kTimedOut;
    pollfd p{fd, events, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (ready > 0) return Wait::kReady;
    if (ready < 0 && errno != EINTR) return Wait::kFailed;
  }
}

// Frames on a worker's socket: the length as 8 bytes (this machine's order: both ends are the
// same program), then the bytes.
std::string frame(std::string_view bytes) {
  const uint64_t size = bytes.size();
  std::string out(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(bytes);
  return out;
}

constexpr uint64_t kMaxRequestBytes = 64u << 20;  // a larger request ends the child (a broken parent)

// Reads exactly n bytes in the child; false at end-of-file or on an error.
bool read_exactly(int fd, char* out, size_t n) {
  while (n > 0) {
    const ssize_t got = read(fd, out, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    out += got;
    n -= static_cast<size_t>(got);
  }
  return true;
}

}  // namespace

std::optional<std::string> WorkerChannel::next() {
  alarm(0);  // idle: a parent that dies closes the socket, and the read below sees end-of-file
  uint64_t size = 0;
  if (!read_exactly(fd_, reinterpret_cast<char*>(&size), sizeof size) || size > kMaxRequestBytes) return std::nullopt;
  std::string request(size, '\0');
  if (!read_exactly(fd_, request.data(), request.size())) return std::nullopt;
  arm_watchdog();
  return request;
}

void WorkerChannel::arm_watchdog() {
  // Busy: SIGALRM's default action ends this child a second after the parent's own deadline,
  // which matters only when the parent is no longer there to kill it (the child outlives the
  // thread that forked it, so PR_SET_PDEATHSIG would fire too early).
  alarm(static_cast<unsigned>((watchdog_.count() + 999) / 1000 + 1));
}

bool WorkerChannel::answer(std::string_view bytes) {
  // send() with MSG_NOSIGNAL: a parent that is gone is a false here, not a SIGPIPE.
  const std::string out = frame(bytes);
  for (std::string_view left = out; !left.empty();) {
    const ssize_t n = send(fd_, left.data(), left.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    left.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

ChildWorker::ChildWorker(const Serve& serve, ChildLimits limits, std::string what)
    : limits_(limits), what_(std::move(what)) {
  int fds[2];
  // A socket rather than two pipes: send() with MSG_NOSIGNAL reports a dead child as an error
  // instead of a SIGPIPE that would end this process.
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw Error(what_ + ": cannot create a socket pair (" + std::strerror(errno) + ")");
  pid_ = start_child(fds, what_, Orphan::kWatchdog, [&serve, this](int fd) {
    WorkerChannel channel(fd, limits_.timeout);
    channel.arm_watchdog();  // serve's own start (before its first next()) is bounded too
    serve(channel);
  });
  fd_ = fds[0];
}

ChildWorker::~ChildWorker() {
  if (pid_ <= 0) return;
  close(fd_);
  kill_and_reap(pid_);
}

bool ChildWorker::ended_while_idle() {
  if (pid_ <= 0) return true;
  int status = 0;
  pid_t r;
  while ((r = waitpid(pid_, &status, WNOHANG)) < 0 && errno == EINTR) {
  }
  if (r == 0) return false;
  close(fd_);
  pid_ = -1;
  return true;
}

void ChildWorker::fail(const std::string& what, const std::string& why) {
  close(fd_);
  kill_and_reap(pid_);
  pid_ = -1;
  throw Error(what + ": " + why);
}

void ChildWorker::fail_with_exit_status(const std::string& what) {
  // The child closed its end: it has exited or is about to (a crash closes it too). Give it a
  // moment to be reaped so that the message can name the signal or status.
  close(fd_);
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) break;
    if ((r < 0 && errno != EINTR) || Clock::now() >= deadline) {
      kill_and_reap(pid_);
      pid_ = -1;
      throw ChildEnded(what + ": closed its end without answering (killed)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  pid_ = -1;
  std::string why = describe_status(status);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) why += " without answering";
  throw ChildEnded(what + ": " + why);
}

std::string ChildWorker::call(std::string_view request, const std::string& call_what) {
  const std::string& what = call_what.empty() ? what_ : call_what;
  if (pid_ <= 0) throw Error(what + ": the child process has ended (an earlier call failed)");
  const auto deadline = Clock::now() + limits_.timeout;
  const auto wait = [&](short events) {
    const Wait w = wait_for(fd_, events, deadline);
    if (w == Wait::kTimedOut)
      fail(what, "did not finish within " + std::to_string(limits_.timeout.count()) + " ms (killed)");
    if (w == Wait::kFailed) fail(what, std::string("poll failed (") + std::strerror(errno) + ")");
  };

  // Send the whole request; the child reads while we write.
  const std::string out = frame(request);
  for (size_t sent = 0; sent < out.size();) {
    wait(POLLOUT);
    const ssize_t n = send(fd_, out.data() + sent, out.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0 && (errno == EPIPE || errno == ECONNRESET)) fail_with_exit_status(what);
    if (n < 0) fail(what, std::string("send failed (") + std::strerror(errno) + ")");
    sent += static_cast<size_t>(n);
  }

  // Read the answer's length, then the answer.
  std::string answer;
  uint64_t size = 0;
  bool have_size = false;
  char buffer[1 << 16];
  for (;;) {
    const size_t want = have_size ? size - answer.size() : sizeof size - answer.size();
    if (want == 0) {
      if (have_size) return answer;
      std::memcpy(&size, answer.data(), sizeof size);
      if (size > limits_.max_answer_bytes)
        fail(what, "answer larger than " + std::to_string(limits_.max_answer_bytes) + " bytes");
      answer.clear();
      answer.reserve(size);
      have_size = true;
      continue;
    }
    wait(POLLIN);
    const ssize_t n = read(fd_, buffer, std::min(sizeof buffer, want));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == ECONNRESET) fail_with_exit_status(what);
    if (n < 0) fail(what, std::string("read failed (") + std::strerror(errno) + ")");
    if (n == 0) fail_with_exit_status(what);
    answer.append(buffer, static_cast<size_t>(n));
  }
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

std::string run_in_child(const std::function<void(int fd)>& work, const ChildLimits& limits, std::string_view what) {
  const std::string name(what);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw Error(name + ": cannot create a pipe (" + std::strerror(errno) + ")");
  const pid_t pid = start_child(fds, name, Orphan::kDieWithForkingThread, work);

  const auto deadline = Clock::now() + limits.timeout;
  const auto fail = [&](const std::string& why) {
    close(fds[0]);
    kill_and_reap(pid);
    throw Error(name + ": " + why);
  };
  const auto timeout_message = [&] {
    return "did not finish within " + std::to_string(limits.timeout.count()) + " ms (killed)";
  };

  std::string answer;
  char buffer[1 << 16];
  for (;;) {
    const Wait w = wait_for(fds[0], POLLIN, deadline);
    if (w == Wait::kTimedOut) fail(timeout_message());
    if (w == Wait::kFailed) fail(std::string("poll failed (") + std::strerror(errno) + ")");
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::string("read failed (") + std::strerror(errno) + ")");
    if (n == 0) break;  // the child closed its end: done or dead
    answer.append(buffer, static_cast<size_t>(n));
    if (answer.size() > limits.max_answer_bytes)
      fail("answer larger than " + std::to_string(limits.max_answer_bytes) + " bytes");
  }
  close(fds[0]);

  // The pipe is closed; the child is exiting or has died. Wait for it within the same deadline.
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw Error(name + ": lost the child process (" + std::strerror(errno) + ")");
    if (Clock::now() >= deadline) {
      kill_and_reap(pid);
      throw Error(name + ": " + timeout_message());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error(name + ": " + describe_status(status));
  return answer;
}

}  // namespace likeness::speech

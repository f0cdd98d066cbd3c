#include "avatar/speech/espeak_child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "avatar/common/error.h"

namespace likeness::speech {
namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void child_main(int fd, pid_t parent, const std::function<void(int)>& work) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);  // the parent died before prctl took effect
  // Drop the descriptors inherited from the parent, above all the write ends of other calls'
  // pipes (a fork from another thread copies them): their readers see end-of-file only once
  // every copy is closed.
  if (fd > 3) close_range(3, static_cast<unsigned>(fd) - 1, 0);
  close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP}) signal(sig, SIG_DFL);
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

}  // namespace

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
    child_main(fds[1], parent, work);
  }
  close(fds[1]);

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
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) fail(timeout_message());
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) fail(std::string("poll failed (") + std::strerror(errno) + ")");
    if (ready == 0) continue;  // the deadline check above ends it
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

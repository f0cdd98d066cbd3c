#pragma once
// Runs code we do not trust to survive its input (eSpeak NG: reported crashes on some texts, a
// hang on long ones, global state, a leak per voice change) in a forked child process that writes
// its answer to a pipe. A crash, a hang or a non-zero exit in the child is a likeness::Error in
// the parent; the parent's state is never touched.
//
// fork() copies only the calling thread. The child therefore does nothing but the work it is
// given and _exit()s (no atexit handlers, no stdio flush of the parent's buffers); glibc keeps
// malloc and stdio usable in a forked child of a threaded process. The work must not wait on
// locks that other threads of the parent might hold. run_in_child's child dies with the thread
// that forked it (PR_SET_PDEATHSIG); a ChildWorker's, below, by its socket and its alarm.
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "avatar/common/error.h"

namespace likeness::speech {

struct ChildLimits {
  std::chrono::milliseconds timeout{30000};  // then the child is killed (SIGKILL)
  size_t max_answer_bytes = 512u << 20;       // an answer larger than this is refused
};

// Forks; the child calls work(fd) and exits 0 when it returns (1 when it throws). The parent reads
// everything written to fd and returns it once the child has exited 0. Throws likeness::Error
// naming `what` when the child was killed by a signal ("crashed (signal 11, Segmentation fault)"),
// exited non-zero, ran past the timeout, wrote too much, or could not be started.
std::string run_in_child(const std::function<void(int fd)>& work, const ChildLimits& limits, std::string_view what);

// For the child's work: writes all of `bytes` to fd, retrying short writes. False on failure.
bool write_all(int fd, std::string_view bytes);

// The child's side of a ChildWorker: requests in, one answer per request out.
class WorkerChannel {
 public:
  WorkerChannel(int fd, std::chrono::milliseconds watchdog) : fd_(fd), watchdog_(watchdog) {}
  // The next request; nullopt once the parent has closed its end (or sent a broken frame).
  // Disarms the watchdog while it waits and arms it again for the request's work.
  std::optional<std::string> next();
  // False when the parent is gone.
  bool answer(std::string_view bytes);
  // SIGALRM ends this child one second after the parent's timeout unless next() is called first.
  void arm_watchdog();

 private:
  int fd_;
  std::chrono::milliseconds watchdog_;  // a request running this long past the parent's timeout ends the child
};

// The child ended (crashed, exited or closed its end) without answering a call: unlike a timeout
// or an oversized answer, not necessarily the request's doing (the child may have been killed
// from outside just before), so a caller may try once more on a new child.
class ChildEnded : public Error {
 public:
  using Error::Error;
};

// A forked child that serves requests for as long as it lives, so that a caller making many calls
// pays for one fork and one start of the untrusted code instead of one per call. The fork's other
// cost is the parent's: every page it writes afterwards is copied once (copy-on-write), which a
// fork per call paid again after every call (measured: motion synthesis right after a per-call
// eSpeak fork took 1.2-3.7 ms per GRID sentence, the same synthesis again 0.34-0.43 ms).
//
// serve(channel) runs in the child (same rules as run_in_child's work); it reads requests with
// channel.next() until that gives nullopt and answers each one. Returning ends the child with 0,
// throwing with 1. call() sends one request and waits for its answer within limits.timeout; a
// crash, a hang (killed), an exit or an oversized answer is a likeness::Error naming the call's
// `what` (the constructor's `what` when empty) and the cause (ChildEnded for a child that ended
// without answering), after which the worker is dead (alive() false) and the caller makes a new
// one. The child does not die with the thread that forked it (no PR_SET_PDEATHSIG): a parent
// that dies closes the socket, which ends an idle child, and a busy one ends by its alarm a
// second after the timeout. The child holds copies of the parent's pages as they were at the
// fork, so memory the parent frees afterwards stays used until the worker ends. Not
// thread-safe: one call at a time per worker.
class ChildWorker {
 public:
  using Serve = std::function<void(WorkerChannel&)>;
  ChildWorker(const Serve& serve, ChildLimits limits, std::string what);
  ~ChildWorker();  // ends the child (SIGKILL: it holds nothing worth saving) and reaps it
  ChildWorker(const ChildWorker&) = delete;
  ChildWorker& operator=(const ChildWorker&) = delete;

  std::string call(std::string_view request, const std::string& what = {});
  bool alive() const { return pid_ > 0; }
  // True (and the worker dead) when the child has ended since its last call, e.g. killed while
  // idle by the out-of-memory killer or an operator; lets a caller start a new one instead of
  // failing the next call.
  bool ended_while_idle();
  pid_t pid() const { return pid_; }

 private:
  [[noreturn]] void fail(const std::string& what, const std::string& why);  // kills, reaps, throws
  [[noreturn]] void fail_with_exit_status(const std::string& what);  // the child closed its end

  ChildLimits limits_;
  std::string what_;
  int fd_ = -1;
  pid_t pid_ = -1;
};

}  // namespace likeness::speech

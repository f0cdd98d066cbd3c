#pragma once
// Runs code we do not trust to survive its input (eSpeak NG: reported crashes on some texts, a
// hang on long ones, global state, a leak per voice change) in a forked child process that writes
// its answer to a pipe. A crash, a hang or a non-zero exit in the child is a likeness::Error in
// the parent; the parent's state is never touched.
//
// fork() copies only the calling thread. The child therefore does nothing but the work it is
// given and _exit()s (no atexit handlers, no stdio flush of the parent's buffers); glibc keeps
// malloc and stdio usable in a forked child of a threaded process. The work must not wait on
// locks that other threads of the parent might hold. The child dies with its parent
// (PR_SET_PDEATHSIG).
#include <chrono>
#include <functional>
#include <string>
#include <string_view>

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

}  // namespace likeness::speech

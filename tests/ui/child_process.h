#pragma once
// The window tests run the real `likeness` program and drive it with xdotool: this starts it
// with stdout and stderr in files, waits for a line it prints, waits for it to end, and kills
// it (only it, by its id) if a test fails half-way.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

extern char** environ;

namespace likeness::test {

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Runs a shell command and returns its stdout; a non-zero status fails the test.
inline std::string shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return out;
  }
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command << " -> " << out;
  return out;
}

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  // Starts `args` (args[0] the program) with stdout/stderr in dir/stdout.txt and dir/stderr.txt.
  bool start(const std::vector<std::string>& args, const std::filesystem::path& dir) {
    out_ = dir / "stdout.txt";
    err_ = dir / "stderr.txt";
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid_, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) pid_ = -1;
    return rc == 0;
  }

  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

  // True once stdout holds `text`; false after `limit` or when the program ended without it.
  bool wait_for_line(const std::string& text, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (out().find(text) != std::string::npos) return true;
      if (pid_ < 0 || poll_exit()) return out().find(text) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  // The exit status once the program ends by itself (128 + signal when killed), -1 after `limit`.
  int wait_exit(std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (pid_ < 0 || poll_exit()) return status_;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
  }

 private:
  bool poll_exit() {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
    pid_ = -1;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }

  pid_t pid_ = -1;
  int status_ = -1;
  std::filesystem::path out_, err_;
};

// Skips without a display; fails (does not skip) without xdotool, which CI installs.
inline bool window_test_preconditions(std::string& why) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    why = "DISPLAY is not set (./run test starts Xvfb)";
    return false;
  }
  return true;
}

inline bool has_xdotool() { return std::system("command -v xdotool >/dev/null 2>&1") == 0; }

}  // namespace likeness::test

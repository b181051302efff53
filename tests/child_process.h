// ChildProcess: starts a program for a multi-process test and makes sure it is gone when the
// test ends (SIGTERM, then SIGKILL after a grace period), so no test leaves orphans behind.
#pragma once
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace davil::test {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // the child goes too if the test dies
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~ChildProcess() { stop(); }

  // Exit code once it has ended by itself within `timeout_ms`, or -1 if still running.
  int wait_exit(int timeout_ms) {
    auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
      if (reap(WNOHANG)) return code_;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
  bool running() { return !reap(WNOHANG); }
  void kill_now(int sig) {
    if (pid_ > 0 && !done_) ::kill(pid_, sig);
  }
  // SIGTERM, wait up to 2 s, then SIGKILL. Returns the exit code (128 + signal if killed).
  int stop() {
    if (pid_ <= 0 || done_) return code_;
    ::kill(pid_, SIGTERM);
    if (wait_exit(2000) >= 0) return code_;
    ::kill(pid_, SIGKILL);
    reap(0);
    return code_;
  }

 private:
  bool reap(int flags) {
    if (done_) return true;
    int status = 0;
    if (waitpid(pid_, &status, flags) != pid_) return false;
    done_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }
  pid_t pid_ = -1;
  bool done_ = false;
  int code_ = -1;
};

}  // namespace davil::test

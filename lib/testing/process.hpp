// Child processes for the LCM tests: spawn, read their output line by line with a deadline, signal,
// reap. A Child kills its process (SIGKILL) when it goes out of scope, so a failing test leaves
// nothing running; PR_SET_PDEATHSIG covers the test process itself dying.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace gravcomp::testing {

class Child {
 public:
  enum Output { Inherit, Pipe, DevNull };

  Child(const std::vector<std::string>& args, Output out = Pipe, Output err = Inherit) {
    int outPipe[2] = {-1, -1}, errPipe[2] = {-1, -1};
    if (out == Pipe && pipe2(outPipe, O_CLOEXEC) != 0) return;
    if (err == Pipe && pipe2(errPipe, O_CLOEXEC) != 0) return;
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(127);
      const int devNull = open("/dev/null", O_RDWR);
      if (out == Pipe) dup2(outPipe[1], 1);
      if (out == DevNull) dup2(devNull, 1);
      if (err == Pipe) dup2(errPipe[1], 2);
      if (err == DevNull) dup2(devNull, 2);
      dup2(devNull, 0);
      execv(argv[0], argv.data());
      _exit(127);
    }
    if (out == Pipe) {
      close(outPipe[1]);
      out_.fd = outPipe[0];
    }
    if (err == Pipe) {
      close(errPipe[1]);
      err_.fd = errPipe[0];
    }
  }

  ~Child() {
    if (running()) kill(pid_, SIGKILL);
    if (pid_ > 0 && !reaped_) waitpid(pid_, &status_, 0);
    if (out_.fd >= 0) close(out_.fd);
    if (err_.fd >= 0) close(err_.fd);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }

  bool running() {
    if (pid_ <= 0 || reaped_) return false;
    if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
    return !reaped_;
  }

  // The next line of stdout (stderr), without its newline; nullopt on EOF or after timeoutMs.
  std::optional<std::string> readLine(int timeoutMs) { return readLineFrom(out_, timeoutMs); }
  std::optional<std::string> readErrLine(int timeoutMs) { return readLineFrom(err_, timeoutMs); }

  // Reads stderr lines until one contains `needle`; false on EOF or timeout.
  bool waitForErr(const std::string& needle, int timeoutMs) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      auto line = readErrLine(static_cast<int>(left.count()));
      if (!line) return false;
      if (line->find(needle) != std::string::npos) return true;
    }
  }

  // Everything the child writes to stdout until it exits (or timeoutMs).
  std::string readAll(int timeoutMs) {
    std::string all;
    while (auto line = readLine(timeoutMs)) all += *line + "\n";
    all += out_.buf;
    out_.buf.clear();
    return all;
  }

  // Sends `sig` and waits up to timeoutMs; returns the exit code (128 + n for signal n) or -1 if it
  // is still running (it is then killed by the destructor).
  int signalAndWait(int sig, int timeoutMs) {
    if (running()) kill(pid_, sig);
    return wait(timeoutMs);
  }

  // Waits up to timeoutMs for the child to exit by itself; exit code as above, -1 if still running.
  int wait(int timeoutMs) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (running()) {
      if (std::chrono::steady_clock::now() > end) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (pid_ <= 0) return -1;
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
    return -1;
  }

 private:
  struct Stream {
    int fd = -1;
    std::string buf;
  };

  static std::optional<std::string> readLineFrom(Stream& s, int timeoutMs) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
      const auto nl = s.buf.find('\n');
      if (nl != std::string::npos) {
        std::string line = s.buf.substr(0, nl);
        s.buf.erase(0, nl + 1);
        return line;
      }
      if (s.fd < 0) return std::nullopt;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{s.fd, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[4096];
      const ssize_t n = read(s.fd, chunk, sizeof chunk);
      if (n <= 0) {
        close(s.fd);
        s.fd = -1;
        continue;
      }
      s.buf.append(chunk, static_cast<std::size_t>(n));
    }
  }

  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  Stream out_, err_;
};

}  // namespace gravcomp::testing

#include "python_plot.hpp"

#include <cerrno>
#include <cstdio>

#include <sys/wait.h>
#include <unistd.h>

namespace gravcomp::cli {
namespace {

bool runWith(const char* python, const char* script, const std::vector<std::string>& args) {
  std::vector<const char*> argv = {python, "-c", script};
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  std::fflush(nullptr);  // or the child's freopen would write the parent's buffered output again
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execvp(python, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

bool runPythonScript(const char* script, const std::vector<std::string>& args) {
  if (!script) return false;
  return runWith("/usr/bin/python3", script, args) || runWith("python3", script, args);
}

}  // namespace gravcomp::cli

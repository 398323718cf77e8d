#pragma once
// Running a command-line tool as a user does, for the tests of the tools: stdout and stderr kept
// apart, the exit code, and a `timeout` guard so that a hang fails the test instead of stalling it.

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

namespace gravcomp_test {

struct ToolRun {
  int code = -1;  ///< the exit code; -1 when it did not exit normally
  std::string out, err;
};

/// `exe args` through the shell (args as a user would type them), at most `seconds`.
inline ToolRun runTool(const std::string& exe, const std::string& args, int seconds) {
  const std::string err_file = ::testing::TempDir() + "/tool_stderr.txt";
  const std::string command = "timeout " + std::to_string(seconds) + " " + exe + " " + args + " 2>" + err_file;
  ToolRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

/// Writes `text` to TempDir()/name and returns the path.
inline std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace gravcomp_test

// Every tool given a file that never ends (/dev/zero) or a named pipe nobody writes to, in each
// option that reads a text file (URDFs, holds, gains, waypoints, scenarios): one line on stderr
// naming the file, exit code 2. A tool that reads without a bound runs into the 20 s watchdog (or
// the 2 GiB address-space limit) instead.

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tool_run.hpp"

namespace {

using gravcomp_test::runTool;
using gravcomp_test::ToolRun;

const std::string kUrdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";

struct Reader {
  std::string tool, before, option, after;  // runs `tool before option FILE after`
};

// The options that read a text file, with what each tool needs besides to get as far as reading it.
std::vector<Reader> readers() {
  const std::string out = " --out-urdf " + ::testing::TempDir() + "/never.urdf";
  const std::string holds = gravcomp_test::writeTempFile("one_hold.csv", "q_shoulder,q_elbow,q_insertion,tau_shoulder,tau_elbow,tau_insertion,f_x,f_y,f_z\n"
                                                                         "0,1.5,0.4,0,0,0,0,0,9.81\n");
  const std::string lcm = " --lcm-url tcpq://127.0.0.1:1";  // never reached: the file fails first
  return {
      {GRAVCOMP_IDENTIFY_EXE, "", "--urdf", " --holds " + holds + out},
      {GRAVCOMP_IDENTIFY_EXE, "--urdf " + kUrdf, " --holds", out},
      {GRAVCOMP_CONTROLLER_EXE, "", "--urdf", lcm},
      {GRAVCOMP_CONTROLLER_EXE, "", "--gains", lcm},
      {GRAVCOMP_CONTROLLER_EXE, "--target waypoints", " --waypoints", lcm},
      {GRAVCOMP_PLANT_EXE, "", "--urdf", lcm},
      {GRAVCOMP_PLANT_EXE, "", "--scenario", lcm},
      {GRAVCOMP_VALIDATE_EXE, "--poses 1", " --urdf", ""},
      {GRAVCOMP_VALIDATE_EXE, "--poses 1", " --scenario", ""},
      {GRAVCOMP_EXPERIMENT_EXE, "--duration 0.05", " --urdf", ""},
      {GRAVCOMP_EXPERIMENT_EXE, "--duration 0.05", " --controller-urdf", ""},
      {GRAVCOMP_EVAL_EXE, "--q 0,0,0 --gravity 0,0,-9.81", " --urdf", ""},
      {GRAVCOMP_ENVELOPE_EXE, "--tilt-max 0", " --urdf", ""},
  };
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

class UntrustedFiles : public ::testing::Test {
 protected:
  // A tool that reads without a bound would take the machine's memory before the watchdog ends
  // it. Sanitizers reserve terabytes of address space, so they run without the limit.
  static void SetUpTestSuite() {
    if (kSanitized) return;
    const rlimit two_gib = {rlim_t(2) << 30, rlim_t(2) << 30};
    setrlimit(RLIMIT_AS, &two_gib);
  }

  static void expectOneLineNamingTheFile(const std::string& file) {
    for (const Reader& r : readers()) {
      const std::string args = r.before + " " + r.option + " " + file + r.after;
      SCOPED_TRACE(r.tool.substr(r.tool.rfind('/') + 1) + " " + args);
      const ToolRun run = runTool(r.tool, args, 20);
      EXPECT_EQ(run.code, 2) << run.err;
      EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
      EXPECT_NE(run.err.find("'" + file + "'"), std::string::npos) << run.err;
    }
  }
};

TEST_F(UntrustedFiles, AFileThatNeverEndsIsOneLineAndExitTwo) { expectOneLineNamingTheFile("/dev/zero"); }

TEST_F(UntrustedFiles, ANamedPipeNobodyWritesToIsOneLineAndExitTwo) {
  const std::string fifo = ::testing::TempDir() + "/nobody_writes";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectOneLineNamingTheFile(fifo);
}

}  // namespace

// The gravcomp-eval command line, run as a real process: the built-in RAVEN model and its URDF
// agree, --accel / --sensor-rpy follow the sensor sign convention, and bad input exits with
// code 2 and a single line on stderr.

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <tuple>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"

namespace {

const std::string kEval = GRAVCOMP_EVAL_EXE;
const std::string kLeftUrdf = std::string(GRAVCOMP_SOURCE_DIR) + "/urdf/raven_left.urdf";
const std::string kRightUrdf = std::string(GRAVCOMP_SOURCE_DIR) + "/urdf/raven_right.urdf";

struct Result {
  int code = -1;  // exit status, or -1 when the process did not exit normally
  std::string out, err;
};

// fork + execv, reading stdout and stderr separately (no shell, so no quoting issues).
Result run(const std::vector<std::string>& args) {
  Result result;
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) {
    ADD_FAILURE() << "pipe: " << std::strerror(errno);
    return result;
  }
  std::vector<std::string> argv_storage{kEval};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork: " << std::strerror(errno);
    return result;
  }
  if (pid == 0) {
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(err_pipe[1], STDERR_FILENO);
    close(out_pipe[0]);
    close(out_pipe[1]);
    close(err_pipe[0]);
    close(err_pipe[1]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_count = 2;
  while (open_count > 0) {
    if (poll(fds, 2, 10000) <= 0) {
      ADD_FAILURE() << "gravcomp-eval timed out or poll failed";
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[4096];
      const ssize_t got = read(fds[k].fd, buffer, sizeof buffer);
      if (got > 0) {
        sinks[k]->append(buffer, static_cast<std::size_t>(got));
      } else {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_count;
      }
    }
  }
  for (auto& fd : fds)
    if (fd.fd >= 0) close(fd.fd);
  int status = 0;
  waitpid(pid, &status, 0);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string describe(const Result& r) { return "exit " + std::to_string(r.code) + "\nstdout: " + r.out + "\nstderr: " + r.err; }

std::string num(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}
std::string list(const Eigen::Vector3d& v) { return num(v.x()) + "," + num(v.y()) + "," + num(v.z()); }

// The numbers of "key": [ ... ] in the JSON line.
std::vector<double> jsonNumbers(const std::string& json, const std::string& key) {
  std::vector<double> out;
  const std::size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos) return out;
  std::size_t pos = json.find('[', at);
  const std::size_t end = json.find(']', pos);
  if (pos == std::string::npos || end == std::string::npos) return out;
  ++pos;
  while (pos < end) {
    char* stop = nullptr;
    const double value = std::strtod(json.c_str() + pos, &stop);
    if (stop == json.c_str() + pos) break;
    out.push_back(value);
    pos = static_cast<std::size_t>(stop - json.c_str());
    while (pos < end && (json[pos] == ',' || json[pos] == ' ')) ++pos;
  }
  return out;
}

std::vector<std::string> jsonStrings(const std::string& json, const std::string& key) {
  std::vector<std::string> out;
  const std::size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos) return out;
  std::size_t pos = json.find('[', at);
  const std::size_t end = json.find(']', pos);
  while (pos != std::string::npos && pos < end) {
    const std::size_t open = json.find('"', pos);
    if (open == std::string::npos || open > end) break;
    const std::size_t close = json.find('"', open + 1);
    out.push_back(json.substr(open + 1, close - open - 1));
    pos = close + 1;
  }
  return out;
}

Eigen::VectorXd tauOf(const Result& r) {
  const std::vector<double> v = jsonNumbers(r.out, "tau");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

::testing::AssertionResult agreeRelative(const Eigen::VectorXd& tau, const Eigen::VectorXd& ref, double tolerance = 1e-9) {
  if (tau.size() != ref.size() || tau.size() == 0)
    return ::testing::AssertionFailure() << "sizes " << tau.size() << " vs " << ref.size();
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  const double error = (tau - ref).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << num(error) << " (scale " << num(scale) << ")\n  " << tau.transpose()
                                       << "\n  " << ref.transpose();
}

// A successful run: exit 0, one JSON line on stdout, nothing (or only warnings) on stderr.
::testing::AssertionResult succeeded(const Result& r, bool stderr_empty = true) {
  if (r.code != 0) return ::testing::AssertionFailure() << describe(r);
  if (r.out.empty() || r.out.back() != '\n' || r.out.find('\n') != r.out.size() - 1)
    return ::testing::AssertionFailure() << "expected one line on stdout: " << describe(r);
  if (stderr_empty && !r.err.empty()) return ::testing::AssertionFailure() << "unexpected stderr: " << describe(r);
  return ::testing::AssertionSuccess();
}

// A usage failure: exit 2, nothing on stdout, exactly one non-empty line on stderr.
::testing::AssertionResult failedWithOneLine(const Result& r) {
  if (r.code != 2) return ::testing::AssertionFailure() << "expected exit 2: " << describe(r);
  if (!r.out.empty()) return ::testing::AssertionFailure() << "unexpected stdout: " << describe(r);
  if (r.err.size() < 2 || r.err.back() != '\n' || r.err.find('\n') != r.err.size() - 1)
    return ::testing::AssertionFailure() << "expected a single line on stderr: " << describe(r);
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

std::vector<Eigen::Vector3d> poses() {
  std::vector<Eigen::Vector3d> out{gravcomp::raven::home(), {0.0, 0.7853981633974483, 0.23}, {1.5707963267948966, 2.356194490192345, 0.56}};
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> j1(0.0, 1.5707963267948966), j2(0.7853981633974483, 2.356194490192345), d3(0.23, 0.56);
  for (int k = 0; k < 4; ++k) out.emplace_back(j1(rng), j2(rng), d3(rng));
  return out;
}

class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text) {
    std::random_device rd;
    path_ = (std::filesystem::temp_directory_path() / ("gravcomp_eval_" + std::to_string(rd()) + "_" + name)).string();
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// ================================================================================================

TEST(EvalCli, ModelAndUrdfGiveTheSameTorques) {
  const std::vector<Eigen::Vector3d> gravities{{0, 0, -9.81}, {0.0, -4.1458922, -8.8907}, {3.1, 2.0, -8.7}};
  for (const auto& [model, urdf, arm] : {std::tuple{"raven-left", kLeftUrdf, gravcomp::raven::Arm::Left},
                                         std::tuple{"raven-right", kRightUrdf, gravcomp::raven::Arm::Right}}) {
    const auto chain = gravcomp::raven::chain(arm);
    for (const Eigen::Vector3d& q : poses()) {
      for (const Eigen::Vector3d& g : gravities) {
        const Result from_model = run({"--model", model, "--q", list(q), "--gravity", list(g)});
        const Result from_urdf = run({"--urdf", urdf, "--q", list(q), "--gravity=" + list(g)});
        ASSERT_TRUE(succeeded(from_model));
        ASSERT_TRUE(succeeded(from_urdf));
        EXPECT_TRUE(agreeRelative(tauOf(from_urdf), tauOf(from_model))) << model << " q = " << list(q);
        // ... and what the library computes in process.
        const Eigen::VectorXd ref = gravcomp::compensation(chain, q, g);
        EXPECT_TRUE(agreeRelative(tauOf(from_model), ref)) << model << " q = " << list(q);
      }
    }
  }
}

TEST(EvalCli, JointNames) {
  for (const std::vector<std::string>& source : {std::vector<std::string>{"--model", "raven-left"},
                                                 std::vector<std::string>{"--model", "raven-right"},
                                                 std::vector<std::string>{"--urdf", kLeftUrdf},
                                                 std::vector<std::string>{"--urdf", kRightUrdf}}) {
    std::vector<std::string> args = source;
    args.insert(args.end(), {"--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"});
    const Result r = run(args);
    ASSERT_TRUE(succeeded(r));
    EXPECT_EQ(jsonStrings(r.out, "joints"), (std::vector<std::string>{"shoulder", "elbow", "insertion"})) << r.out;
    EXPECT_EQ(jsonNumbers(r.out, "tau").size(), 3u) << r.out;
  }
}

TEST(EvalCli, AccelIsMinusGravity) {
  for (const Eigen::Vector3d& q : poses()) {
    const Result accel = run({"--model", "raven-left", "--q", list(q), "--accel", "0,0,9.81"});
    const Result gravity = run({"--model", "raven-left", "--q", list(q), "--gravity", "0,0,-9.81"});
    ASSERT_TRUE(succeeded(accel));
    ASSERT_TRUE(succeeded(gravity));
    EXPECT_TRUE(agreeRelative(tauOf(accel), tauOf(gravity)));
    EXPECT_GT(tauOf(gravity).cwiseAbs().maxCoeff(), 0.01);
  }
}

TEST(EvalCli, AccelWithSensorRpyIsRotatedMinusF) {
  // g_B = R_BS (-f_S), R = Rz(yaw) Ry(pitch) Rx(roll), written out here by hand.
  auto rotation = [](double r, double p, double y) {
    Eigen::Matrix3d rx, ry, rz;
    rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
    ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
    rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
    return Eigen::Matrix3d(rz * ry * rx);
  };
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cases{
      {{0.3, -0.2, 1.1}, {0.5, 1.2, 9.4}},
      {{3.14159, 0.0, 0.0}, {0.0, 0.0, -9.81}},  // sensor mounted upside down
      {{0.0, 0.4363323129985824, 0.0}, {-4.1, 0.0, 8.9}},
      {{-1.2, 0.7, -2.5}, {2.0, -3.0, 7.5}},
  };
  for (const auto& [rpy, f] : cases) {
    const Eigen::Vector3d g = rotation(rpy.x(), rpy.y(), rpy.z()) * (-f);
    for (const Eigen::Vector3d& q : poses()) {
      const Result accel = run({"--urdf", kLeftUrdf, "--q", list(q), "--accel", list(f), "--sensor-rpy", list(rpy)});
      const Result gravity = run({"--urdf", kLeftUrdf, "--q", list(q), "--gravity", list(g)});
      ASSERT_TRUE(succeeded(accel));
      ASSERT_TRUE(succeeded(gravity));
      EXPECT_TRUE(agreeRelative(tauOf(accel), tauOf(gravity))) << "rpy " << list(rpy) << ", f " << list(f);
    }
  }
}

TEST(EvalCli, OutsideLimitsWarnsButSucceeds) {
  const Result r = run({"--model", "raven-left", "--q", "2.0,0.2,0.7", "--gravity", "0,0,-9.81"});
  ASSERT_TRUE(succeeded(r, /*stderr_empty=*/false));
  EXPECT_TRUE(contains(r.err, "warning"));
  EXPECT_TRUE(contains(r.err, "shoulder"));
  EXPECT_TRUE(contains(r.err, "elbow"));
  EXPECT_TRUE(contains(r.err, "insertion"));
  EXPECT_EQ(jsonNumbers(r.out, "tau").size(), 3u);
  // Inside the limits: no warning.
  EXPECT_TRUE(succeeded(run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"})));
}

TEST(EvalCli, Help) {
  const Result r = run({"--help"});
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "--q"));
}

// --- bad arguments: exit 2, one line on stderr ----------------------------------------------------

TEST(EvalCli, MissingQ) {
  const Result r = run({"--model", "raven-left", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(r));
  EXPECT_TRUE(contains(r.err, "--q"));
}

TEST(EvalCli, WrongCountOfQ) {
  for (const std::string q : {"0.1,0.2", "0.1,0.2,0.3,0.4", "0.1"}) {
    const Result r = run({"--model", "raven-left", "--q", q, "--gravity", "0,0,-9.81"});
    EXPECT_TRUE(failedWithOneLine(r)) << q;
    // The message's numbers: the values given (counted here by their commas) and the RAVEN's 3 joints.
    const long given = static_cast<long>(std::count(q.begin(), q.end(), ',')) + 1;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.err, m, std::regex(R"(--q has (\d+) values but the chain has (\d+) joints)"))) << r.err;
    EXPECT_EQ(std::stol(m[1]), given) << r.err;
    EXPECT_EQ(std::stol(m[2]), 3) << r.err;
  }
}

TEST(EvalCli, NonNumbersInQ) {
  for (const std::string q : {"nan,1,0.4", "0.5,NaN,0.4", "0.5,inf,0.4", "0.5,1,", "0.5,,0.4", "0.5,1,0.4x", "", "1e999,1,0.4"}) {
    const Result r = run({"--model", "raven-left", "--q", q, "--gravity", "0,0,-9.81"});
    EXPECT_TRUE(failedWithOneLine(r)) << "--q '" << q << "'";
  }
}

TEST(EvalCli, BadGravityValues) {
  for (const std::string g : {"0,0", "0,0,-9.81,1", "0,nan,-9.81", "down"}) {
    EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--gravity", g}))) << g;
    EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--accel", g}))) << g;
  }
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--accel", "0,0,9.81", "--sensor-rpy", "1,2"})));
}

TEST(EvalCli, UnknownOption) {
  const Result r = run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81", "--frobnicate", "1"});
  EXPECT_TRUE(failedWithOneLine(r));
  EXPECT_TRUE(contains(r.err, "frobnicate"));
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "stray", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"})));
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--gravity"})));  // no value
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"})));
}

TEST(EvalCli, BothGravityAndAccel) {
  const Result r = run({"--model", "raven-left", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81", "--accel", "0,0,9.81"});
  EXPECT_TRUE(failedWithOneLine(r));
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--q", "0.5,1.5,0.4"})));  // neither
}

TEST(EvalCli, UnknownModel) {
  const Result r = run({"--model", "raven-middle", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(r));
  EXPECT_TRUE(contains(r.err, "raven-middle"));
  // Both or neither of --model / --urdf.
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--urdf", kLeftUrdf, "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"})));
  EXPECT_TRUE(failedWithOneLine(run({"--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"})));
}

TEST(EvalCli, MissingUrdfFile) {
  const std::string path = std::string(GRAVCOMP_BINARY_DIR) + "/no/such/robot.urdf";
  const Result r = run({"--urdf", path, "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(r));
  EXPECT_TRUE(contains(r.err, path));
}

TEST(EvalCli, MalformedUrdfFile) {
  const TempFile file("broken.urdf", "<robot name=\"broken\"><link name=\"base\"><joint name=\"j\" type=\"revolute\">");
  const Result r = run({"--urdf", file.path(), "--q", "0.5", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(r));
  EXPECT_TRUE(contains(r.err, file.path()));
  // Well-formed XML that is not a usable robot (a negative mass) fails the same way.
  const TempFile negative("negative.urdf",
                          "<robot name=\"neg\"><link name=\"base\"/><joint name=\"j\" type=\"continuous\"><parent link=\"base\"/>"
                          "<child link=\"arm\"/></joint><link name=\"arm\"><inertial><mass value=\"-1\"/>"
                          "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>");
  const Result n = run({"--urdf", negative.path(), "--q", "0.5", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(n));
  EXPECT_TRUE(contains(n.err, "arm"));
}

TEST(EvalCli, TreeNeedsTipAndIgnoresWhatHangsFromTheBase) {
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  const std::string mass = "<inertial><origin xyz=\"0.2 0 0\"/><mass value=\"1\"/>"
                           "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";
  const TempFile tree("tree.urdf",
                      "<robot name=\"tree\"><link name=\"base\"/>"
                      "<joint name=\"left_joint\" type=\"revolute\"><parent link=\"base\"/><child link=\"left_link\"/>"
                      "<axis xyz=\"0 1 0\"/>" + limit + "</joint><link name=\"left_link\">" + mass + "</link>"
                      "<joint name=\"right_joint\" type=\"revolute\"><parent link=\"base\"/><child link=\"right_link\"/>"
                      "<axis xyz=\"0 1 0\"/>" + limit + "</joint><link name=\"right_link\">" + mass + "</link></robot>");
  const Result no_tip = run({"--urdf", tree.path(), "--q", "0.1", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(no_tip));
  EXPECT_TRUE(contains(no_tip.err, "left_link"));
  EXPECT_TRUE(contains(no_tip.err, "right_link"));
  const Result with_tip = run({"--urdf", tree.path(), "--tip", "left_link", "--q", "0.1", "--gravity", "0,0,-9.81"});
  // right_joint hangs from the base, so it belongs to the base: nothing to warn about.
  ASSERT_TRUE(succeeded(with_tip));
  EXPECT_EQ(jsonStrings(with_tip.out, "joints"), std::vector<std::string>{"left_joint"});
  // 1 kg, 0.2 m out along x, about y: hold torque -m g r cos(q).
  ASSERT_EQ(tauOf(with_tip).size(), 1);
  EXPECT_NEAR(tauOf(with_tip)[0], -1.0 * 9.81 * 0.2 * std::cos(0.1), 1e-12);
}

TEST(EvalCli, TipOption) {
  // --tip link3 ends the chain at frame 3 (same joints, same torques); an unknown tip is an error.
  const Result a = run({"--urdf", kLeftUrdf, "--tip", "link3", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"});
  const Result b = run({"--urdf", kLeftUrdf, "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"});
  ASSERT_TRUE(succeeded(a));
  ASSERT_TRUE(succeeded(b));
  EXPECT_TRUE(agreeRelative(tauOf(a), tauOf(b)));
  const Result c = run({"--urdf", kLeftUrdf, "--tip", "link9", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"});
  EXPECT_TRUE(failedWithOneLine(c));
  EXPECT_TRUE(contains(c.err, "link9"));
  EXPECT_TRUE(failedWithOneLine(run({"--model", "raven-left", "--tip", "link3", "--q", "0.5,1.5,0.4", "--gravity", "0,0,-9.81"})));
}

}  // namespace

namespace {
const std::string kMobile = std::string(GRAVCOMP_SOURCE_DIR) + "/test/urdf/robots/mobile_manipulator.urdf";
const std::string kDualArm = std::string(GRAVCOMP_SOURCE_DIR) + "/test/urdf/robots/dual_arm_torso.urdf";

TEST(EvalCli, BaseTipAndFoldedJoints) {
  const std::vector<std::string> chain = {"--urdf", kDualArm, "--base", "pedestal", "--tip", "right_hand"};
  const auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> args = chain;
    args.insert(args.end(), more.begin(), more.end());
    return run(args);
  };
  const std::vector<std::string> pose = {"--q", "0.2,0.3,-0.4,0.5,0.1,-0.2,0.3,0.1", "--gravity", "1,-2,-9.5"};
  std::vector<std::string> args = pose;
  const Result hanging = with(args);
  ASSERT_TRUE(succeeded(hanging, /*stderr_empty=*/false)) << describe(hanging);  // warns about the folded arm and head
  EXPECT_EQ(jsonStrings(hanging.out, "joints").front(), "waist_joint");
  EXPECT_EQ(jsonStrings(hanging.out, "joints").size(), 8u);
  // --folded moves the other arm (repeatable; the two forms agree), which changes the waist's load.
  args.insert(args.end(), {"--folded", "left_arm_2_joint=1.2,left_arm_4_joint=-0.6"});
  const Result one = with(args);
  args = pose;
  args.insert(args.end(), {"--folded", "left_arm_2_joint=1.2", "--folded=left_arm_4_joint=-0.6"});
  const Result two = with(args);
  ASSERT_TRUE(succeeded(one, false)) << describe(one);
  ASSERT_TRUE(succeeded(two, false)) << describe(two);
  EXPECT_EQ(tauOf(one), tauOf(two));
  EXPECT_GT(std::abs(tauOf(one)[0] - tauOf(hanging)[0]), 0.1);
  // Names that are not folded joints, a mimic, a name given twice, a bad value: one line, exit 2.
  for (const std::string bad : {"right_arm_2_joint=0.1", "nobody=1", "left_arm_2_joint=1,left_arm_2_joint=2", "left_arm_2_joint=x",
                                "left_arm_2_joint"}) {
    args = pose;
    args.insert(args.end(), {"--folded", bad});
    EXPECT_TRUE(failedWithOneLine(with(args))) << bad;
  }
  // --q is still given once only.
  args = pose;
  args.insert(args.end(), {"--q", "0,0,0,0,0,0,0,0"});
  EXPECT_TRUE(contains(with(args).err, "given twice"));
}

TEST(EvalCli, DescribeSaysWhatWasRead) {
  const Result r = run({"--urdf", kMobile, "--base", "base_link", "--tip", "tool_frame", "--describe", "--folded", "head_pan_joint=0.5"});
  ASSERT_EQ(r.code, 0) << describe(r);
  for (const char* part : {"base 'base_link'", "tip 'tool_frame'", "7 joints", "torso_lift_joint: prismatic", "limits [0, 0.35] m",
                           "merged (fixed joints): torso_antenna_link, sensor_mount_link", "carried", "head_pan_joint: revolute",
                           "at 0.5", "finger_right_joint", "mimics 'finger_left_joint'", "warnings: 5", "triangle",
                           "negative principal moment"})
    EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
  // The first joint carries everything from the torso out: the links, their fixed parts and the folded bodies.
  EXPECT_TRUE(contains(r.out, "carried 20.86 kg")) << r.out;
}

TEST(EvalCli, NamesWithControlCharactersAreValidJson) {
  const TempFile file("control.urdf",
                      "<robot name=\"r\"><link name=\"base\"/><link name=\"l1\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/>"
                      "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
                      "<joint name=\"tab&#9;and&#10;newline\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/>"
                      "<axis xyz=\"0 1 0\"/></joint></robot>");
  const Result r = run({"--urdf", file.path(), "--q", "1e-320", "--gravity", "0,0,-9.81"});  // a denormal is a number
  ASSERT_TRUE(succeeded(r)) << describe(r);
  EXPECT_TRUE(contains(r.out, "\"tab\\u0009and\\u000anewline\"")) << r.out;
  // Bytes that are not UTF-8 become U+FFFD; UTF-8 passes as it is.
  const TempFile latin1("latin1.urdf", "<?xml version=\"1.0\" encoding=\"UTF-8\"?><robot name=\"r\"><link name=\"base\"/><link name=\"l1\"/>"
                                       "<joint name=\"gelenk_\xe9_\xc3\xa9\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/>"
                                       "<axis xyz=\"0 1 0\"/></joint></robot>");
  const Result bytes = run({"--urdf", latin1.path(), "--q", "0", "--gravity", "0,0,-9.81"});
  ASSERT_TRUE(succeeded(bytes)) << describe(bytes);
  EXPECT_TRUE(contains(bytes.out, "\"gelenk_\\ufffd_\xc3\xa9\"")) << bytes.out;
  for (const char c : r.out.substr(0, r.out.size() - 1)) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << r.out;
}
}  // namespace

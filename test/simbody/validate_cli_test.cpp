// gravcomp-validate as a user runs it: the RAVEN default and a random URDF pass; bad input exits 2.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "random_urdf.hpp"

namespace {
struct CliRun {
  int code;
  std::string out;
};

CliRun run(const std::string& arguments) {
  const std::string command = GRAVCOMP_BINARY_DIR "/bin/gravcomp-validate " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string out;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(ValidateCli, RavenDefaultPassesAndPrintsTheTables) {
  const CliRun r = run("--poses 4");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| rock axis=x min=10 max=20 freq=1 | turning |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rocking base"), std::string::npos);
  EXPECT_NE(r.out.find("| y | 25 deg |"), std::string::npos);  // the RAVEN tilt table
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
}

TEST(ValidateCli, AnyUrdfAndACustomMotion) {
  gravcomp::testing::RandomUrdfGenerator generator(77);
  const std::string path = gravcomp::testing::RandomUrdfGenerator::write(generator.make(7), ::testing::TempDir() + "/validate7.urdf");
  const CliRun r = run("--urdf " + path + " --poses 3 --motion 'rock axis=[0,1,1] min=0 max=30 freq=0.7'");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| rock axis=[0,1,1] min=0 max=30 freq=0.7 | turning |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("RAVEN II at home"), std::string::npos);  // only for the RAVEN arms
}

TEST(ValidateCli, BadInputExitsTwoWithOneLine) {
  for (const char* arguments : {"--urdf /nonexistent.urdf", "--motion wobble", "--poses 0", "--bogus 1",
                                "--scenario /nonexistent.txt"}) {
    const CliRun r = run(arguments);
    EXPECT_EQ(r.code, 2) << arguments << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << arguments << "\n" << r.out;
  }
}
}  // namespace

#include "gravcomp/sensor.hpp"
#include "gravcomp/simbody/harness.hpp"

namespace {
// gravcomp-eval's rotating-base mode (--omega --alpha --sensor-pos) against Simbody's hold torque.
std::vector<double> evalTau(const std::string& arguments) {
  const std::string command = GRAVCOMP_BINARY_DIR "/bin/gravcomp-eval " + arguments;
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer;
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  if (pipe) pclose(pipe);
  std::vector<double> tau;
  const auto open = out.find("\"tau\": [");
  if (open == std::string::npos) return tau;
  std::stringstream list(out.substr(open + 8, out.find(']', open) - open - 8));
  for (std::string item; std::getline(list, item, ',');) tau.push_back(std::stod(item));
  return tau;
}

std::string csv(const Eigen::Vector3d& v) {
  char text[200];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", v.x(), v.y(), v.z());
  return text;
}

TEST(EvalCli, RotatingBaseModeMatchesSimbody) {
  gravcomp::testing::RandomUrdfGenerator generator(515);
  const std::string path = gravcomp::testing::RandomUrdfGenerator::write(generator.make(6), ::testing::TempDir() + "/eval6.urdf");
  gravcomp::simbody::SimbodyArm truth(path, gravcomp::simbody::parseMotion("rock axis=[1,2,0] min=-15 max=25 freq=0.8 pivot=[0.1,0,0.2]"));
  gravcomp::simbody::SensorMount mount;
  mount.position = Eigen::Vector3d(0.2, -0.1, 0.05);
  const Eigen::Vector3d rpy(0.3, -0.4, 1.2);
  mount.rotation = gravcomp::rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
  for (double t : {0.1, 0.45, 1.3}) {
    const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -1.0, 0.8);
    const auto reading = truth.sensor(t, mount);
    const Eigen::VectorXd hold = truth.holdTorque(t, q);
    char qtext[400];
    std::snprintf(qtext, sizeof qtext, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", q[0], q[1], q[2], q[3], q[4], q[5]);
    const auto tau = evalTau("--urdf " + path + " --q " + qtext + " --accel " + csv(reading.specific_force) + " --sensor-rpy " +
                             csv(rpy) + " --sensor-pos " + csv(mount.position) + " --omega " +
                             csv(mount.rotation * reading.angular_velocity) + " --alpha " +
                             csv(mount.rotation * reading.angular_acceleration));
    ASSERT_EQ(tau.size(), 6u) << "t = " << t;
    const double scale = std::max(1.0, hold.cwiseAbs().maxCoeff());
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(tau[static_cast<std::size_t>(i)], hold[i], 1e-9 * scale) << "joint " << i << ", t = " << t;
  }
}
}  // namespace

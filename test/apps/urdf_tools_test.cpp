// Every tool that reads a URDF, run as a user would: --base, --tip, --strict and --folded are
// understood the same way, and a hostile file (a loop of joints, a self-loop, /dev/zero, a
// floating joint on the chain) ends in one line on stderr and exit 2, never a hang or a crash.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "tool_run.hpp"

namespace {

using gravcomp_test::ToolRun;

ToolRun run(const std::string& exe, const std::string& args) { return gravcomp_test::runTool(exe, args, 20); }
std::string write(const std::string& name, const std::string& text) { return gravcomp_test::writeTempFile(name, text); }

const std::string kMass = "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";
std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
}

const std::string kMobile = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/mobile_manipulator.urdf";
const std::vector<std::string> kTools = {GRAVCOMP_EVAL_EXE, GRAVCOMP_VALIDATE_EXE, GRAVCOMP_PLANT_EXE, GRAVCOMP_CONTROLLER_EXE};
// What each tool needs besides the URDF to get as far as reading it.
std::string extra(const std::string& tool) {
  if (tool == GRAVCOMP_EVAL_EXE) return "--q 0,0 --gravity 0,0,-9.81";
  if (tool == GRAVCOMP_VALIDATE_EXE) return "--poses 1";
  return "--lcm-url tcpq://127.0.0.1:1";  // never reached: the URDF fails first
}

TEST(UrdfTools, HostileFilesEndInOneLineAndExitTwo) {
  const std::string loop = write("tools_loop.urdf", "<robot name=\"r\"><link name=\"base\"/><link name=\"a\">" + kMass +
                                                        "</link><link name=\"b\">" + kMass + "</link>" +
                                                        joint("j1", "revolute", "base", "a") + joint("j2", "revolute", "a", "b") +
                                                        joint("back", "fixed", "b", "a") + "</robot>");
  const std::string self = write("tools_self.urdf", "<robot name=\"r\"><link name=\"base\"/><link name=\"a\">" + kMass + "</link>" +
                                                        joint("j1", "revolute", "base", "a") + joint("me", "fixed", "a", "a") + "</robot>");
  for (const std::string& tool : kTools) {
    for (const auto& [file, expected] : std::vector<std::pair<std::string, std::string>>{
             {loop, "loop"}, {self, "itself"}, {"/dev/zero", "NUL"}, {kMobile + " --tip tool_frame", "odom_to_base"}}) {
      SCOPED_TRACE(tool + " --urdf " + file);
      const ToolRun r = run(tool, "--urdf " + file + " " + extra(tool));
      EXPECT_EQ(r.code, 2) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    }
  }
}

// Simbody writes some errors over several lines: every tool folds them into one.
TEST(UrdfTools, SimbodysErrorsEndInOneLine) {
  std::ifstream in(GRAVCOMP_SOURCE_DIR "/urdf/six_axis_arm.urdf");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "<origin xyz=\"0 0 0.28\"/>";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "<origin xyz=\"0 0 1e200\"/>");  // a COM Simbody cannot hold
  const std::string huge = write("tools_huge_com.urdf", text);
  const ToolRun r = run(GRAVCOMP_VALIDATE_EXE, "--urdf " + huge + " --poses 1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("Simbody"), std::string::npos) << r.err;
}

TEST(UrdfTools, EveryToolTakesTheBaseAndStrict) {
  for (const std::string& tool : kTools) {
    SCOPED_TRACE(tool);
    // An unknown base is named; --strict refuses the floating joint even above the base.
    ToolRun r = run(tool, "--urdf " + kMobile + " --base no_such_link --tip tool_frame " + extra(tool));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("no_such_link"), std::string::npos) << r.err;
    r = run(tool, "--urdf " + kMobile + " --base base_link --tip tool_frame --strict " + extra(tool));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("floating"), std::string::npos) << r.err;
  }
}

TEST(UrdfTools, ValidatePassesOnAChosenBaseWithFoldedJointsMoved) {
  const ToolRun r = run(GRAVCOMP_VALIDATE_EXE, "--urdf " + kMobile +
                                               " --base base_link --tip tool_frame --poses 3 --folded head_pan_joint=0.5,head_tilt_joint=-0.4"
                                               " --folded finger_left_joint=0.03");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("7 joints torso_lift_joint arm_1_joint"), std::string::npos) << r.out;
  const ToolRun mimic = run(GRAVCOMP_VALIDATE_EXE, "--urdf " + kMobile + " --base base_link --tip tool_frame --folded finger_right_joint=0.01");
  EXPECT_EQ(mimic.code, 2);
  EXPECT_NE(mimic.err.find("mimic"), std::string::npos) << mimic.err;
}

}  // namespace

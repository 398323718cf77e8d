// The JSON that gravcomp-experiment and gravcomp-identify write, when their input holds a name
// that is UTF-8 ("é") and a byte that is not (Latin-1 0xe9, 0xff): Python's json module must read
// it as strict UTF-8, with the UTF-8 kept and each bad byte turned into U+FFFD.

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"
#include "tool_run.hpp"

namespace {

using gravcomp_test::runTool;
using gravcomp_test::ToolRun;
using gravcomp_test::writeTempFile;

// Prints json.dumps(document[key]) in ASCII (\uXXXX escapes); fails on bytes that are not UTF-8
// and on JSON that does not parse.
const char* kReadKey = "import json, sys\n"
                       "document = json.loads(open(sys.argv[1], 'rb').read().decode('utf-8', 'strict'))\n"
                       "print(json.dumps(document[sys.argv[2]], ensure_ascii=True))\n";

// The value of `key` in the JSON file at `path`, as Python writes it back in ASCII.
std::string keyAsAscii(const std::string& path, const std::string& key) {
  const std::string script = writeTempFile("read_key.py", kReadKey);
  const ToolRun r = runTool("python3", script + " " + path + " " + key, 20);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.out;
}

void skipWithoutPython() {
  if (runTool("python3", "-c pass", 20).code != 0) GTEST_SKIP() << "python3 is not installed";
}

TEST(JsonOutputs, ExperimentKeepsUtf8AndReplacesBytesThatAreNot) {
  skipWithoutPython();
  const std::string json = ::testing::TempDir() + "/experiment.json";
  const ToolRun r = runTool(GRAVCOMP_EXPERIMENT_EXE, "--duration 0.05 --name 'caf\xc3\xa9-\xff-\xe9' --json " + json, 60);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(keyAsAscii(json, "name"), "\"caf\\u00e9-\\ufffd-\\ufffd\"\n");
}

// A one-joint pendulum whose joint's name is "gelenk_" + Latin-1 é + "_" + UTF-8 é.
const std::string kJoint = "gelenk_\xe9_\xc3\xa9";
const std::string kPendulum =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?><robot name=\"r\"><link name=\"base\"/><link name=\"l1\"><inertial><origin xyz=\"0.1 0 0.02\"/><mass value=\"1\"/>"
    "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
    "<joint name=\"" + kJoint + "\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 1 0\"/></joint></robot>";

TEST(JsonOutputs, IdentifyReportKeepsUtf8AndReplacesBytesThatAreNot) {
  skipWithoutPython();
  const std::string urdf = writeTempFile("pendulum_latin1.urdf", kPendulum);
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(gravcomp::specFromUrdfFile(urdf));
  ASSERT_EQ(chain.jointNames().front(), kJoint);
  // Holds on a level base: the torques the pendulum needs, from the library's own model.
  std::ostringstream csv;
  csv.precision(17);
  csv << "q_" << kJoint << ",tau_" << kJoint << ",f_x,f_y,f_z\n";
  for (int k = 0; k < 12; ++k) {
    Eigen::VectorXd q(1);
    q[0] = -1.5 + 0.25 * k;
    const Eigen::VectorXd tau = gravcomp::compensation(chain, q, Eigen::Vector3d(0, 0, -9.81));
    csv << q[0] << "," << tau[0] << ",0,0,9.81\n";
  }
  const std::string holds = writeTempFile("pendulum_latin1.csv", csv.str());
  const std::string report = ::testing::TempDir() + "/latin1_report.md";
  const ToolRun r = runTool(GRAVCOMP_IDENTIFY_EXE, "--urdf " + urdf + " --holds " + holds + " --out-urdf " + ::testing::TempDir() +
                                                       "/latin1_identified.urdf --report " + report, 60);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_EQ(keyAsAscii(::testing::TempDir() + "/latin1_report.json", "joints"), "[\"gelenk_\\ufffd_\\u00e9\"]\n");
}

}  // namespace

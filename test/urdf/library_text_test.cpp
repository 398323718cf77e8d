// The core's texts for people and scripts, called as a library: describeChain() and
// envelopeText() / envelopeJson(). Each is checked against what was written by hand for a small
// URDF (or the numbers it reports), and against what gravcomp-eval and gravcomp-envelope print,
// so that the Python binding and the tools show the same text.

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "gravcomp/describe.hpp"
#include "gravcomp/envelope.hpp"
#include "gravcomp/envelope_report.hpp"
#include "gravcomp/urdf.hpp"
#include "tool_run.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;

constexpr double kDeg = M_PI / 180.0;

// Two chain links, a tool fixed to the first, a folded joint beside it (masses 2, 0.5, 1, 0.25 kg).
const char* kSmallUrdf = R"(<robot name="small">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 2"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
  <link name="l1"><inertial><mass value="2"/><origin xyz="0.1 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="fix" type="fixed"><parent link="l1"/><child link="tool1"/><origin xyz="0 0 0.2"/></joint>
  <link name="tool1"><inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="50" velocity="1"/></joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="jf" type="revolute"><parent link="l1"/><child link="f1"/><origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <link name="f1"><inertial><mass value="0.25"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>)";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

gravcomp::UrdfOptions tip(const std::string& link) {
  gravcomp::UrdfOptions options;
  options.tip = link;
  return options;
}

TEST(DescribeChain, SaysWhatWasWrittenInTheUrdf) {
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfString(kSmallUrdf, tip("l2"), "small.urdf");
  Chain<double, Dynamic> chain(spec);
  ASSERT_EQ(chain.setFoldedJoint(0, 0.2), gravcomp::Status::Ok);
  const std::string text = gravcomp::describeChain(spec, chain);
  for (const char* line : {
           "chain: base 'base' (frame B) -> tip 'l2', 2 joints, 1 folded\n",
           // 2 + 0.5 (merged) + 0.25 (folded) kg, carrying l2's 1 kg too
           "  1. j1: revolute, axis 0 0 1, limits [-1, 1] rad, effort 10, speed 2, link 'l1' 2.75 kg, carried 3.75 kg\n"
           "     merged (fixed joints): tool1\n",
           "  2. j2: prismatic, axis 1 0 0, limits [0, 0.5] m, effort 50, speed 1, link 'l2' 1 kg, carried 1 kg\n",
           "tool point: 0 0 0 m in link 'l2'\n",
           "  jf: revolute from link 'l1', at 0.2, limits [-0.5, 0.5], body 'f1' 0.25 kg (0.25 kg with what hangs from it)\n",
           "\nwarnings: 1\n  joint 'jf' is off the chain"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\nin:\n" << text;
}

TEST(DescribeChain, IsWhatGravcompEvalDescribePrints) {
  const std::string small = gravcomp_test::writeTempFile("describe_small.urdf", kSmallUrdf);
  const std::string raven = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  for (const auto& [path, link, folded] : {std::tuple<std::string, std::string, std::string>{small, "l2", "jf=0.2"},
                                           {raven, "", ""}}) {
    const gravcomp::ChainSpec spec = gravcomp::specFromUrdfFile(path, tip(link));
    Chain<double, Dynamic> chain(spec);
    if (!folded.empty()) {
      ASSERT_EQ(chain.setFoldedJoint(0, 0.2), gravcomp::Status::Ok);
    }
    const auto r = gravcomp_test::runTool(GRAVCOMP_EVAL_EXE, "--urdf " + path + (link.empty() ? "" : " --tip " + link) +
                                                                 (folded.empty() ? "" : " --folded " + folded) + " --describe", 60);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, gravcomp::describeChain(spec, chain)) << path;
  }
}

// The options gravcomp-envelope turns `--tilt-max 20 --accel-vertical -2,2 --accel-horizontal 3 --grid 6` into.
gravcomp::BaseMotionLimits limits() {
  gravcomp::BaseMotionLimits b;
  b.tilt_max = 20 * kDeg;
  b.vertical_min = -2.0;
  b.vertical_max = 2.0;
  b.horizontal_max = 3.0;
  return b;
}

// The number after `"key": ` at or after `from` in `json`.
double numberAfter(const std::string& json, const std::string& key, std::size_t& from) {
  from = json.find("\"" + key + "\": ", from);
  if (from == std::string::npos) return NAN;
  from += key.size() + 4;
  return std::strtod(json.c_str() + from, nullptr);
}

TEST(EnvelopeReport, JsonCarriesTheEnvelopesNumbersToTheLastDigit) {
  const Chain<double, Dynamic> chain(gravcomp::specFromUrdfString(kSmallUrdf, tip("l2"), "small.urdf"));
  gravcomp::EnvelopeOptions options;
  options.grid = 6;
  const gravcomp::Envelope envelope = gravcomp::actuatorEnvelope(chain, limits(), options);
  const std::string json = gravcomp::envelopeJson(chain, limits(), options, envelope);
  std::size_t at = 0;
  for (const gravcomp::OutputWorstCase& joint : envelope.joints) {
    EXPECT_EQ(numberAfter(json, "worst_torque", at), joint.worst);
    EXPECT_EQ(numberAfter(json, "signed_torque", at), joint.signed_value);
    EXPECT_EQ(numberAfter(json, "level_torque", at), joint.level);
  }
  EXPECT_EQ(numberAfter(json, "tilt_max_deg", at), 20.0);
  EXPECT_EQ(numberAfter(json, "configurations", at), static_cast<double>(envelope.swept));
  EXPECT_NE(json.find("\"payload\": null"), std::string::npos);
  EXPECT_EQ(json.back(), '\n');
  EXPECT_EQ(json.find('\n'), json.size() - 1);  // one line
  const std::string text = gravcomp::envelopeText("small", chain, limits(), options, envelope);
  EXPECT_EQ(text.rfind("gravcomp-envelope: small, 2 joints\nbase motion: tilt up to 20 deg", 0), 0u) << text;
  EXPECT_NE(text.find("sweep: 36 configurations (6 per joint, the full grid)"), std::string::npos) << text;
}

TEST(EnvelopeReport, IsWhatGravcompEnvelopePrintsAndWrites) {
  const std::string urdf = gravcomp_test::writeTempFile("envelope_small.urdf", kSmallUrdf);
  const std::string json = ::testing::TempDir() + "/envelope_small.json";
  const auto r = gravcomp_test::runTool(GRAVCOMP_ENVELOPE_EXE, "--urdf " + urdf + " --tip l2 --tilt-max 20 --accel-vertical -2,2 "
                                                               "--accel-horizontal 3 --grid 6 --payload l2,0.5 --json " + json, 120);
  ASSERT_EQ(r.code, 0) << r.err;
  const Chain<double, Dynamic> chain(gravcomp::specFromUrdfFile(urdf, tip("l2")));
  gravcomp::EnvelopeOptions options;
  options.grid = 6;
  options.payload_link = 1;
  options.payload_mass_max = 0.5;
  const gravcomp::Envelope envelope = gravcomp::actuatorEnvelope(chain, limits(), options);
  EXPECT_EQ(r.out, gravcomp::envelopeText(urdf, chain, limits(), options, envelope));
  EXPECT_EQ(readFile(json), gravcomp::envelopeJson(chain, limits(), options, envelope));
}

}  // namespace

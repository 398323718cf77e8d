// identifyFromHolds(), identifySummary() and writeIdentifiedUrdf() called as a library: the
// identified URDF reproduces the truth model the holds came from, the summary is what
// gravcomp-identify prints and the URDF what it writes, and nominal parameters write back the
// nominal masses.

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification/holds_csv.hpp"
#include "gravcomp/identified_urdf.hpp"
#include "gravcomp/identify_run.hpp"
#include "gravcomp/identify_summary.hpp"
#include "gravcomp/urdf.hpp"
#include "random_urdf.hpp"
#include "tool_run.hpp"
#include "truth_models.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp_test::worstError;

constexpr double kDeg = M_PI / 180.0;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(IdentifyFromHolds, TheWrittenUrdfIsTheTruthTheHoldsCameFrom) {
  gravcomp::testing::RandomUrdfGenerator generator(21);
  const std::string xml = generator.make(5).xml;
  Chain<double, Dynamic> truth(gravcomp::specFromUrdfString(xml));
  gravcomp_test::RandomChainGenerator random(21);
  for (int j = 0; j < 5; ++j) ASSERT_EQ(truth.setPayload(j, random.uniform(0.05, 0.4), random.vector(0.05)), gravcomp::Status::Ok);
  const auto holds = gravcomp_test::makeHolds(truth, random, 200, 25 * kDeg);
  const gravcomp::IdentifyOutcome outcome = gravcomp::identifyFromHolds(xml, "random5.urdf", {}, holds, {});
  ASSERT_TRUE(outcome.written_ok) << outcome.written.worst_mismatch;
  EXPECT_EQ(outcome.folds, 5);
  EXPECT_EQ(outcome.held_out_rms.size(), 5);
  EXPECT_LE(outcome.rms_after.maxCoeff(), 1e-6 * gravcomp_test::largestTorque(holds));
  EXPECT_GT(outcome.rms_before.maxCoeff(), 1e-3);
  const Chain<double, Dynamic> identified(gravcomp::specFromUrdfString(outcome.written.xml));
  EXPECT_LE(worstError(identified, truth, gravcomp_test::makeHolds(truth, random, 50, 25 * kDeg)), 1e-6 * gravcomp_test::largestTorque(holds));
}

TEST(IdentifyFromHolds, SummaryAndUrdfAreWhatGravcompIdentifyPrintsAndWrites) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  gravcomp_test::RandomChainGenerator random(8);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(gravcomp::specFromUrdfFile(urdf), random));
  const Eigen::Vector3d rpy(0.2, -0.3, 0.9), bias(0.04, -0.02, 0.01);
  const auto made = gravcomp_test::makeHolds(truth, random, 60, 25 * kDeg, 0.0, gravcomp::rotationFromRpy(rpy[0], rpy[1], rpy[2]), bias);
  const std::string csv = gravcomp_test::writeTempFile("run_raven.csv", gravcomp_test::holdsCsv(truth, made));
  const std::string out = ::testing::TempDir() + "/run_raven.urdf";
  const auto r = gravcomp_test::runTool(GRAVCOMP_IDENTIFY_EXE, "--urdf " + urdf + " --holds " + csv + " --sensor-rpy 0.1,0,0.5 "
                                        "--estimate-mounting --estimate-bias --offsets --out-urdf " + out, 60);
  ASSERT_EQ(r.code, 0) << r.err;

  const std::string xml = gravcomp::readUrdfText(urdf);
  const auto holds = gravcomp::identification::readHolds(csv, Chain<double, Dynamic>(gravcomp::specFromUrdfString(xml, {}, urdf)));
  gravcomp::IdentifyOptions options;
  options.sensor_rpy = Eigen::Vector3d(0.1, 0.0, 0.5);
  options.estimate_mounting = options.estimate_bias = options.offsets = true;
  const gravcomp::IdentifyOutcome outcome = gravcomp::identifyFromHolds(xml, urdf, {}, holds, options);
  EXPECT_EQ(r.out, gravcomp::identifySummary(outcome) + "wrote " + out + "\n");
  EXPECT_EQ(readFile(out), outcome.written.xml);
  EXPECT_LT((outcome.sensor_bias - bias).norm(), 1e-5);
}

TEST(WriteIdentifiedUrdf, NominalParametersWriteTheNominalMasses) {
  gravcomp::testing::RandomUrdfGenerator generator(4);
  const std::string xml = generator.make(4).xml;
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfString(xml);
  Chain<double, Dynamic> chain(spec);
  gravcomp_test::RandomChainGenerator random(4);
  const auto holds = gravcomp_test::makeHolds(chain, random, 20, 20 * kDeg);
  const gravcomp::identification::MassIdentifier<Dynamic> identifier(chain, gravcomp::identification::Settings{});
  const gravcomp::WrittenModel written = gravcomp::writeIdentifiedUrdf(xml, "random4.urdf", {}, spec, identifier.nominal(),
                                                                       1.0, holds, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  EXPECT_LE(written.worst_mismatch, 1e-9 * std::max(1.0, gravcomp_test::largestTorque(holds)));
  const Chain<double, Dynamic> reloaded(gravcomp::specFromUrdfString(written.xml));
  for (int j = 0; j < chain.size(); ++j) EXPECT_NEAR(reloaded.mass(j), chain.mass(j), 1e-12 * std::max(1.0, chain.mass(j))) << j;
  std::vector<std::string> merged;
  for (const gravcomp::JointSpec& joint : spec.joints)
    for (const std::string& link : joint.merged_links)
      if (link != joint.link_name) merged.push_back(link);
  EXPECT_EQ(written.cleared_links, merged);
}

TEST(PhysicalFixText, SaysWhichLinkAndWhy) {
  gravcomp::identification::PhysicalFix fix;
  fix.link = 1;
  fix.cause = gravcomp::identification::PhysicalFix::Cause::NegativeMass;
  fix.changes_fit = true;
  fix.unconstrained_mass = -0.25;
  EXPECT_EQ(gravcomp::physicalFixText(fix, {"a", "b"}),
            "link 'b': the holds themselves give it a mass of -0.25 kg, which no body has; held at 0 kg with no first moment and the rest refitted");
  fix.changes_fit = false;
  fix.cause = gravcomp::identification::PhysicalFix::Cause::FirstMomentWithoutMass;
  EXPECT_EQ(gravcomp::physicalFixText(fix, {"a", "b"}),
            "link 'b': the smallest change from nominal gave it a first moment without mass; moved to 0 kg with no first moment along "
            "combinations the holds cannot see (the fit is unchanged)");
}

}  // namespace

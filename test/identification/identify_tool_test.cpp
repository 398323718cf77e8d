// gravcomp-identify as a user runs it: holds files written from truth models the nominal URDF does
// not know (payloads on every link of a random 7-joint URDF with fixed side branches; the RAVEN
// with a turned accelerometer), the identified URDF loaded back, level-only data reported
// rank-deficient, and every bad input one line on stderr with exit 2.

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"
#include "random_urdf.hpp"
#include "tool_run.hpp"
#include "truth_models.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::identification::Hold;
using gravcomp_test::worstError;

constexpr double kDeg = M_PI / 180.0;

using gravcomp_test::holdsCsv;
using gravcomp_test::ToolRun;

ToolRun identify(const std::string& args) { return gravcomp_test::runTool(GRAVCOMP_IDENTIFY_EXE, args, 60); }

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

std::string writeFile(const std::string& name, const std::string& text) { return gravcomp_test::writeTempFile(name, text); }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The row with one column's value replaced.
std::string replaceColumn(const std::string& header, const std::string& row, const std::string& column, const std::string& value) {
  std::vector<std::string> names, values;
  std::stringstream h(header), r(row);
  for (std::string f; std::getline(h, f, ',');) names.push_back(f);
  for (std::string f; std::getline(r, f, ',');) values.push_back(f);
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == column) values[k] = value;
  std::string out = header + "\n";
  for (std::size_t k = 0; k < values.size(); ++k) out += (k ? "," : "") + values[k];
  return out + "\n";
}

TEST(IdentifyTool, RandomSevenJointUrdfWithSideBranches) {
  gravcomp::testing::RandomUrdfGenerator generator(12);
  const gravcomp::testing::RandomUrdf urdf = generator.make(7);
  const std::string nominal_path = writeFile("nominal7.urdf", urdf.xml);
  const Chain<double, Dynamic> nominal(gravcomp::specFromUrdfFile(nominal_path));
  Chain<double, Dynamic> truth(gravcomp::specFromUrdfFile(nominal_path));
  gravcomp_test::RandomChainGenerator random(12);
  for (int j = 0; j < 7; ++j) ASSERT_EQ(truth.setPayload(j, random.uniform(0.05, 0.4), random.vector(0.05)), gravcomp::Status::Ok);
  const auto holds = gravcomp_test::makeHolds(truth, random, 300, 25 * kDeg);
  const std::string csv = writeFile("holds7.csv", holdsCsv(truth, holds));
  const std::string out = temp("identified7.urdf"), report = temp("report7.md");
  const ToolRun r = identify("--urdf " + nominal_path + " --holds " + csv + " --out-urdf " + out + " --report " + report);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  const Chain<double, Dynamic> identified(gravcomp::specFromUrdfFile(out));
  const auto held_out = gravcomp_test::makeHolds(truth, random, 100, 25 * kDeg);
  EXPECT_LE(worstError(identified, truth, held_out), 1e-6 * gravcomp_test::largestTorque(holds));
  EXPECT_GT(worstError(nominal, truth, held_out), 1e-2);
  const std::string md = readFile(report);
  for (const char* section : {"## Hold torques per joint", "## Parameters", "## Side branches", "Condition number", "Held out", "tilted holds", "## Identified combinations"})
    EXPECT_NE(md.find(section), std::string::npos) << section;
  EXPECT_NE(readFile(temp("report7.json")).find("\"rank\""), std::string::npos);
}

TEST(IdentifyTool, RavenWithATurnedSensorAndBias) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  const Chain<double, Dynamic> nominal(gravcomp::specFromUrdfFile(urdf));
  gravcomp_test::RandomChainGenerator random(3);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(gravcomp::specFromUrdfFile(urdf), random));
  const Eigen::Vector3d rpy(0.4, -1.1, 2.5), bias(0.05, -0.08, 0.03);
  const Eigen::Matrix3d mounting = gravcomp::rotationFromRpy(rpy[0], rpy[1], rpy[2]);
  const auto holds = gravcomp_test::makeHolds(truth, random, 200, 25 * kDeg, 0.0, mounting, bias);
  const std::string csv = writeFile("holds_raven.csv", holdsCsv(truth, holds));
  const ToolRun r = identify("--urdf " + urdf + " --holds " + csv + " --estimate-mounting --estimate-bias --out-urdf " + temp("raven_id.urdf"));
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const std::size_t at = r.out.find("\nsensor-rpy: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  double found[3] = {0, 0, 0}, found_bias[3] = {0, 0, 0};
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "\nsensor-rpy: %lf,%lf,%lf", &found[0], &found[1], &found[2]), 3);
  const std::size_t bias_at = r.out.find("\nsensor-bias: ");
  ASSERT_NE(bias_at, std::string::npos) << r.out;
  ASSERT_EQ(std::sscanf(r.out.c_str() + bias_at, "\nsensor-bias: %lf,%lf,%lf", &found_bias[0], &found_bias[1], &found_bias[2]), 3);
  const Eigen::Matrix3d estimated = gravcomp::rotationFromRpy(found[0], found[1], found[2]);
  EXPECT_LT(Eigen::AngleAxisd(estimated.transpose() * mounting).angle(), 1e-6);
  EXPECT_LT((Eigen::Vector3d(found_bias[0], found_bias[1], found_bias[2]) - bias).norm(), 1e-5);
}

// The static friction of paired holds whose two sides were taken at different tilts (the base
// moved between them), as gravcomp-identify --friction prints it: the pair's gravity differs, so
// only the difference of the residuals against the identified model is the friction.
TEST(IdentifyTool, FrictionFromPairsTakenAtDifferentTilts) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  gravcomp_test::RandomChainGenerator random(9);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(gravcomp::specFromUrdfFile(urdf), random));
  const Eigen::Vector3d friction(0.3, 0.25, 1.5);
  std::vector<Hold> holds;
  for (int pose = 0; pose < 40; ++pose) {
    auto pair = gravcomp_test::makeHolds(truth, random, 2, 25 * kDeg);  // two tilts ...
    pair[1].q = pair[0].q;                                              // ... at one pose
    pair[1].tau = gravcomp::compensation(truth, pair[1].q, Eigen::Vector3d(-pair[1].specific_force));
    pair[0].tau += friction;  // from below: the friction held the arm up
    pair[1].tau -= friction;
    holds.insert(holds.end(), pair.begin(), pair.end());
  }
  // A pair cut short: its hold from below, friction and all, without the one from above.
  auto lone = gravcomp_test::makeHolds(truth, random, 1, 25 * kDeg);
  lone[0].tau += friction;
  holds.push_back(lone[0]);
  std::string csv = holdsCsv(truth, holds);
  std::string paired;
  std::istringstream lines(csv);
  int row = -1;
  for (std::string line; std::getline(lines, line); ++row)
    paired += line + (row < 0 ? ",pair,side\n" : "," + std::to_string(row / 2) + (row % 2 ? ",1\n" : ",-1\n"));
  const ToolRun r = identify("--urdf " + urdf + " --holds " + writeFile("holds_friction.csv", paired) + " --friction --out-urdf " +
                             temp("friction_id.urdf"));
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const std::size_t at = r.out.find("\nfriction: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  double found[3] = {0, 0, 0};
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "\nfriction: %lf,%lf,%lf", &found[0], &found[1], &found[2]), 3);
  // The pairs' gravity (up to 25 degrees apart) would be off by far more.
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(found[j], friction[j], 1e-3 * friction[j]) << "joint " << j + 1;
  EXPECT_NE(r.out.find("friction-pairs: 40"), std::string::npos) << r.out;
  // The masses come from the holds with the friction taken out, the lone hold's too.
  const Chain<double, Dynamic> identified(gravcomp::specFromUrdfFile(temp("friction_id.urdf")));
  const auto check = gravcomp_test::makeHolds(truth, random, 50, 25 * kDeg);
  EXPECT_LT(worstError(identified, truth, check), 1e-3);
  // Without --friction the same holds give a model off by far more.
  const ToolRun plain = identify("--urdf " + urdf + " --holds " + temp("holds_friction.csv") + " --out-urdf " + temp("plain_id.urdf"));
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_GT(worstError(Chain<double, Dynamic>(gravcomp::specFromUrdfFile(temp("plain_id.urdf"))), truth, check), 1e-2);
}

TEST(IdentifyTool, LevelOnlyHoldsAreRankDeficientNotAnError) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/six_axis_arm.urdf";
  const Chain<double, Dynamic> nominal(gravcomp::specFromUrdfFile(urdf));
  gravcomp_test::RandomChainGenerator random(4);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(gravcomp::specFromUrdfFile(urdf), random));
  const auto holds = gravcomp_test::makeHolds(truth, random, 80, 0.0);
  const ToolRun r = identify("--urdf " + urdf + " --holds " + writeFile("level.csv", holdsCsv(truth, holds)) + " --out-urdf " +
                             temp("level_id.urdf"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rank-deficient"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept nominal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(0 tilted)"), std::string::npos) << r.out;
  // Level holds are predicted: the identified model reproduces them.
  const Chain<double, Dynamic> identified(gravcomp::specFromUrdfFile(temp("level_id.urdf")));
  EXPECT_LE(worstError(identified, truth, gravcomp_test::makeHolds(truth, random, 20, 0.0)), 1e-6 * gravcomp_test::largestTorque(holds));
}

TEST(IdentifyTool, MasslessTruthAndZeroTorquesWriteAPhysicalUrdf) {
  // The truth's last link has no mass; then nothing at all (a log without torques).
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  gravcomp::ChainSpec light = gravcomp::specFromUrdfFile(urdf);
  light.joints.back().link.mass = 0.0;
  const Chain<double, Dynamic> truth(light);
  gravcomp_test::RandomChainGenerator random(8);
  auto holds = gravcomp_test::makeHolds(truth, random, 60, 25 * kDeg);
  for (int round = 0; round < 2; ++round) {
    const std::string out = temp("massless.urdf");
    const ToolRun r = identify("--urdf " + urdf + " --holds " + writeFile("massless.csv", holdsCsv(truth, holds)) + " --out-urdf " + out +
                               (round ? " --offsets" : ""));
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    const Chain<double, Dynamic> identified(gravcomp::specFromUrdfFile(out));
    for (int j = 0; j < 3; ++j) EXPECT_GE(identified.linkMass(j), 0.0);
    if (round == 0) {
      EXPECT_LE(worstError(identified, truth, gravcomp_test::makeHolds(truth, random, 20, 25 * kDeg)), 1e-6);
    }
    for (Hold& h : holds) h.tau.setZero();
  }
}

// The library says why a mass was held at zero in numbers; the tool words them, on stdout and in
// the report.
TEST(IdentifyTool, AMassTheHoldsMakeNegativeIsHeldAtZeroAndSaid) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  const Chain<double, Dynamic> truth(gravcomp::specFromUrdfFile(urdf));
  Chain<double, Dynamic> heavier(gravcomp::specFromUrdfFile(urdf));
  // Torques of the truth less a 0.8 kg payload on the last (prismatic) link: a negative mass there.
  ASSERT_EQ(heavier.setPayload(2, 0.8, Eigen::Vector3d(0.0, 0.0, 0.05)), gravcomp::Status::Ok);
  gravcomp_test::RandomChainGenerator random(10);
  auto holds = gravcomp_test::makeHolds(truth, random, 40, 25 * kDeg);
  for (Hold& h : holds) {
    const Eigen::Vector3d g = -h.specific_force;
    h.tau = 2.0 * gravcomp::compensation(truth, h.q, g) - gravcomp::compensation(heavier, h.q, g);
  }
  const std::string report = temp("negative.md");
  const ToolRun r = identify("--urdf " + urdf + " --holds " + writeFile("negative.csv", holdsCsv(truth, holds)) + " --out-urdf " +
                             temp("negative.urdf") + " --report " + report);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const std::string said = "link '" + truth.linkNames()[2] + "': the holds themselves give it a mass of -";
  EXPECT_NE(r.out.find("physical: " + said), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("which no body has; held at 0 kg with no first moment and the rest refitted\n"), std::string::npos) << r.out;
  EXPECT_NE(readFile(report).find("## Physical masses\n\n- " + said), std::string::npos);
}

TEST(IdentifyTool, LevelHoldsLeaveTheUnseenMountingAxisAsGiven) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/six_axis_arm.urdf";
  const Chain<double, Dynamic> chain(gravcomp::specFromUrdfFile(urdf));
  gravcomp_test::RandomChainGenerator random(9);
  const auto holds = gravcomp_test::makeHolds(chain, random, 60, 0.0);
  const ToolRun r = identify("--urdf " + urdf + " --holds " + writeFile("level6.csv", holdsCsv(chain, holds)) +
                             " --estimate-mounting --estimate-bias --sensor-rpy 0,0,0.3 --out-urdf " + temp("level6.urdf"));
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const std::size_t at = r.out.find("\nsensor-rpy: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  double rpy[3];
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "\nsensor-rpy: %lf,%lf,%lf", &rpy[0], &rpy[1], &rpy[2]), 3);
  // Level holds fix gravity's direction (level here) but not the turn about it: the yaw stays as given.
  EXPECT_LT(Eigen::AngleAxisd(gravcomp::rotationFromRpy(rpy[0], rpy[1], rpy[2]).transpose() * gravcomp::rotationFromRpy(0.0, 0.0, 0.3)).angle(), 1e-6)
      << r.out << r.err;
  EXPECT_NE(r.out.find("axis of the mounting is not seen"), std::string::npos) << r.out;
}

TEST(IdentifyTool, BadInputIsOneLineAndExitTwo) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
  const Chain<double, Dynamic> chain(gravcomp::specFromUrdfFile(urdf));
  gravcomp_test::RandomChainGenerator random(5);
  const std::string good = holdsCsv(chain, gravcomp_test::makeHolds(chain, random, 5, 20 * kDeg));
  const std::string header = good.substr(0, good.find('\n'));
  const std::string first_row = good.substr(good.find('\n') + 1, good.find('\n', good.find('\n') + 1) - good.find('\n') - 1);
  std::string nan_row = first_row;
  nan_row.replace(0, nan_row.find(','), "nan");
  std::string no_f_x = header;
  no_f_x.replace(no_f_x.find(",f_x"), 4, ",g_x");
  const std::string unknown = header + ",q_elbow_typo\n" + first_row + ",0.1\n";
  const std::string tau_folded = header + ",tau_nothing\n" + first_row + ",0.1\n";
  const std::string out = " --out-urdf " + temp("never.urdf");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"no holds", "--urdf " + urdf + out},
      {"no out-urdf", "--urdf " + urdf + " --holds " + writeFile("good.csv", good)},
      {"missing file", "--urdf " + urdf + " --holds /nonexistent/holds.csv" + out},
      {"empty file", "--urdf " + urdf + " --holds " + writeFile("empty.csv", "") + out},
      {"header only", "--urdf " + urdf + " --holds " + writeFile("header.csv", header + "\n") + out},
      {"NaN", "--urdf " + urdf + " --holds " + writeFile("nan.csv", header + "\n" + nan_row + "\n") + out},
      {"missing f_x", "--urdf " + urdf + " --holds " + writeFile("nofx.csv", no_f_x + "\n" + first_row + "\n") + out},
      {"unknown joint", "--urdf " + urdf + " --holds " + writeFile("unknown.csv", unknown) + out},
      {"tau of no chain joint", "--urdf " + urdf + " --holds " + writeFile("taufolded.csv", tau_folded) + out},
      {"short row", "--urdf " + urdf + " --holds " + writeFile("short.csv", header + "\n1,2,3\n") + out},
      {"absurd accelerometer", "--urdf " + urdf + " --holds " + writeFile("absurd.csv", header + "\n1e4" + first_row.substr(first_row.find(',')) + "\n") + out},
      {"bad sensor-rpy", "--urdf " + urdf + " --holds " + writeFile("good.csv", good) + " --sensor-rpy 1,2" + out},
      {"bad URDF", "--urdf " + writeFile("broken.urdf", "<robot name='x'><link name='a'>") + " --holds " + writeFile("good.csv", good) + out},
      {"huge torque", "--urdf " + urdf + " --holds " + writeFile("hugetau.csv", replaceColumn(header, first_row, "tau_shoulder", "1e160")) + out},
      {"absurd joint position", "--urdf " + urdf + " --holds " + writeFile("hugeq.csv", replaceColumn(header, first_row, "q_insertion", "1e20")) + out},
      {"a directory", "--urdf " + urdf + " --holds " + ::testing::TempDir() + out},
      {"report over the URDF", "--urdf " + urdf + " --holds " + writeFile("good.csv", good) + " --out-urdf " + temp("same.md") + " --report " + temp("same.md")},
      {"report as json", "--urdf " + urdf + " --holds " + writeFile("good.csv", good) + out + " --report " + temp("r.json")},
      {"report into nowhere", "--urdf " + urdf + " --holds " + writeFile("good.csv", good) + out + " --report /nonexistent/dir/r.md"},
      {"unknown last option", "--urdf " + urdf + " --holds " + writeFile("good.csv", good) + out + " --bogus"},
  };
  for (const auto& [what, args] : cases) {
    const ToolRun r = identify(args);
    EXPECT_EQ(r.code, 2) << what << ": " << r.err << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("gravcomp-identify: ", 0), 0u) << what << ": " << r.err;
  }
  // What a file may hold: a byte order mark, values too small for a double.
  std::string bom = "\xEF\xBB\xBF" + good;
  EXPECT_EQ(identify("--urdf " + urdf + " --holds " + writeFile("bom.csv", bom) + " --out-urdf " + temp("bom.urdf")).code, 0);
  EXPECT_EQ(identify("--urdf " + urdf + " --holds " + writeFile("tiny.csv", replaceColumn(header, first_row, "f_x", "1e-400")) +
                     " --out-urdf " + temp("tiny.urdf")).code, 0);
  std::ifstream never(temp("never.urdf"));
  EXPECT_FALSE(never.good());
}

}  // namespace

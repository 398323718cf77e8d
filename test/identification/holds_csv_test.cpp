// The holds file read as a table (no chain) and then as a chain's holds: the numbers are the ones
// written, the columns land on the chain's joints and folded joints by name, and each fault is one
// HoldsError naming the file (and line), from the step that can see it.

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/identification/holds_csv.hpp"
#include "gravcomp/raven.hpp"

namespace {

using gravcomp::identification::HoldsError;
using gravcomp::identification::HoldsTable;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The RAVEN's three joints (shoulder, elbow, insertion), with a folded joint "wrist" on its last
// link and a mimic "mirror" following it.
gravcomp::Chain<double, gravcomp::Dynamic> ravenWithFoldedJoints() {
  gravcomp::ChainSpec spec = gravcomp::raven::spec(gravcomp::raven::Arm::Left);
  gravcomp::FoldedJointSpec wrist;
  wrist.name = "wrist";
  wrist.link_name = "wrist_link";
  wrist.chain_link = 2;
  wrist.link.mass = 0.1;
  gravcomp::FoldedJointSpec mirror = wrist;
  mirror.name = "mirror";
  mirror.link_name = "mirror_link";
  mirror.mimic_of = 0;
  spec.folded = {wrist, mirror};
  return gravcomp::Chain<double, gravcomp::Dynamic>(spec);
}

// Columns in no particular order, a comment column, a blank line, a CRLF line end.
const std::string kHeader = "tau_elbow,f_z,q_insertion,note,q_shoulder,f_x,q_wrist,tau_shoulder,q_elbow,f_y,tau_insertion";
const std::string kFile = kHeader + "\n"
    "0.5,9.8,0.3,first,0.1,0.01,0.25,-1.5,1.2,0.02,2.5\n"
    "\n"
    "-0.25,9.7,0.4,second,0.2,-0.5,-0.125,1e-3,1.3,1.5,3.5\r\n";

std::string errorOf(const std::string& text, bool with_chain) {
  const std::string path = write("fault.csv", text);
  try {
    if (with_chain) gravcomp::identification::readHolds(path, ravenWithFoldedJoints());
    else gravcomp::identification::readHoldsTable(path);
  } catch (const HoldsError& e) {
    return e.what();
  }
  return "no error";
}

TEST(HoldsTable, HoldsTheNumbersWrittenByColumnName) {
  const std::string path = write("holds.csv", kFile);
  const HoldsTable table = gravcomp::identification::readHoldsTable(path);
  EXPECT_EQ(table.joint_names, (std::vector<std::string>{"insertion", "shoulder", "elbow"}));  // header order
  EXPECT_EQ(table.extra_q_names, std::vector<std::string>{"wrist"});
  EXPECT_EQ(table.lines, (std::vector<int>{2, 4}));
  EXPECT_EQ(table.source, path);
  ASSERT_EQ(table.q.rows(), 2);
  Eigen::MatrixXd q(2, 3), tau(2, 3), f(2, 3), extra(2, 1);
  q << 0.3, 0.1, 1.2, 0.4, 0.2, 1.3;
  tau << 2.5, -1.5, 0.5, 3.5, 1e-3, -0.25;
  f << 0.01, 0.02, 9.8, -0.5, 1.5, 9.7;
  extra << 0.25, -0.125;
  EXPECT_EQ(table.q, q);
  EXPECT_EQ(table.tau, tau);
  EXPECT_EQ(table.f, f);
  EXPECT_EQ(table.extra_q, extra);
}

TEST(HoldsTable, TextReadsAsTheFileWithItsSourceInMessages) {
  const HoldsTable file = gravcomp::identification::readHoldsTable(write("holds.csv", kFile));
  const HoldsTable text = gravcomp::identification::readHoldsTableText(kFile, "holds of run.lcmlog");
  EXPECT_EQ(text.source, "holds of run.lcmlog");
  EXPECT_EQ(text.lines, file.lines);
  for (auto names : {&HoldsTable::joint_names, &HoldsTable::extra_q_names, &HoldsTable::columns}) EXPECT_EQ(text.*names, file.*names);
  for (auto matrix : {&HoldsTable::q, &HoldsTable::tau, &HoldsTable::f, &HoldsTable::extra_q}) EXPECT_EQ(text.*matrix, file.*matrix);
  try {
    gravcomp::identification::readHoldsTableText(kHeader + "\n", "holds of run.lcmlog");
    ADD_FAILURE() << "no HoldsError";
  } catch (const HoldsError& e) {
    EXPECT_STREQ(e.what(), "holds file 'holds of run.lcmlog': has no row of holds after its header");
  }
}

TEST(HoldsTable, BecomesTheChainsHoldsInItsJointOrder) {
  const auto chain = ravenWithFoldedJoints();
  const std::vector<gravcomp::identification::Hold> holds =
      gravcomp::identification::holdsForChain(gravcomp::identification::readHoldsTable(write("holds.csv", kFile)), chain);
  ASSERT_EQ(holds.size(), 2u);
  EXPECT_EQ(holds[1].q, Eigen::Vector3d(0.2, 1.3, 0.4));
  EXPECT_EQ(holds[1].tau, Eigen::Vector3d(1e-3, -0.25, 3.5));
  EXPECT_EQ(holds[1].specific_force, Eigen::Vector3d(-0.5, 1.5, 9.7));
  ASSERT_EQ(holds[1].folded.size(), 1u);
  EXPECT_EQ(holds[1].folded[0].first, chain.foldedIndex("wrist"));
  EXPECT_EQ(holds[1].folded[0].second, -0.125);
  // The one-step reader gives the same holds.
  const auto direct = gravcomp::identification::readHolds(write("holds.csv", kFile), chain);
  for (std::size_t k = 0; k < holds.size(); ++k) {
    EXPECT_EQ(direct[k].q, holds[k].q);
    EXPECT_EQ(direct[k].tau, holds[k].tau);
    EXPECT_EQ(direct[k].specific_force, holds[k].specific_force);
    EXPECT_EQ(direct[k].folded, holds[k].folded);
  }
}

TEST(HoldsTable, FaultsWithoutAChainAreTheTables) {
  const std::string at = "holds file '" + ::testing::TempDir() + "/fault.csv': ";
  const std::string row = "0.5,9.8,0.3,first,0.1,0.01,0.25,-1.5,1.2,0.02,2.5";
  EXPECT_EQ(errorOf(kHeader + ",q_elbow\n" + row + ",1\n", false), at + "column 'q_elbow' appears twice");
  EXPECT_EQ(errorOf("q_a,tau_a,f_x,f_y\n", false), at + "no column f_z");
  EXPECT_EQ(errorOf(kHeader + "\n", false), at + "has no row of holds after its header");
  EXPECT_EQ(errorOf(kHeader + "\n1,2\n", false), at + "line 2 has 2 fields, the header 11");
  EXPECT_EQ(errorOf(kHeader + "\n" + row + "\n0.5,9.8,0.3,x,0.1,0.01,inf,-1.5,1.2,0.02,2.5\n", false),
            at + "line 3, column 'q_wrist': 'inf' is not a finite number");
  EXPECT_EQ(errorOf(kHeader + "\n0.5,9.8,0.3,x,0.1,0.01,0.25,-2e7,1.2,0.02,2.5\n", false),
            at + "line 2: tau_shoulder = -2e+07 is beyond any actuator (1e7 N m or N)");
  EXPECT_EQ(errorOf(kHeader + "\n0.5,0.8,0.3,x,0.1,0.01,0.25,-1.5,1.2,0.02,2.5\n", false),
            at + "line 2: the accelerometer read |f| = 0.800312 m/s^2, which is no static hold (expected about 9.81)");
  EXPECT_EQ(errorOf(std::string("q_a,f_x\0,f_y\n", 14), false), at + "the header holds a NUL byte: not a text file");
  // What needs a chain is not the table's: a joint of any name, a joint position of any size.
  EXPECT_EQ(errorOf("q_any,tau_any,f_x,f_y,f_z\n1e6,0,0,0,9.81\n", false), "no error");
}

TEST(HoldsTable, FaultsThatNeedTheChainAreFoundWithIt) {
  const auto chain = ravenWithFoldedJoints();
  const std::string at = "holds file '" + ::testing::TempDir() + "/fault.csv': ";
  const std::string known = " (chain joints: shoulder, elbow, insertion)";
  const std::string row = "0.5,9.8,0.3,first,0.1,0.01,0.25,-1.5,1.2,0.02,2.5";
  EXPECT_EQ(errorOf(kHeader + ",q_mirror\n" + row + ",0\n", true), at + "column 'q_mirror' names no joint of the chain or folded joint" + known);
  EXPECT_EQ(errorOf(kHeader + ",tau_wrist\n" + row + ",0\n", true), at + "column 'tau_wrist' names no joint of the chain" + known);
  std::string no_tau = kHeader;
  no_tau.replace(no_tau.find("tau_elbow"), 9, "xau_elbow");
  EXPECT_EQ(errorOf(no_tau + "\n" + row + "\n", true), at + "no column tau_elbow");
  EXPECT_EQ(errorOf(kHeader + "\n0.5,9.8,0.9,x,0.1,0.01,0.25,-1.5,1.2,0.02,2.5\n", true),
            at + "line 2: q_insertion = 0.9 is far outside the joint's range (0.03 to 0.76 with the margin)");
  // The same faults through holdsForChain() on a table read without the chain.
  const HoldsTable table = gravcomp::identification::readHoldsTable(write("fault.csv", kHeader + ",tau_wrist\n" + row + ",0\n"));
  try {
    gravcomp::identification::holdsForChain(table, chain);
    ADD_FAILURE() << "no error";
  } catch (const HoldsError& e) {
    EXPECT_EQ(std::string(e.what()), at + "column 'tau_wrist' names no joint of the chain" + known);
  }
  // A header for another robot is said before a bad row.
  EXPECT_EQ(errorOf(kHeader + ",q_other\n1,2\n", true), at + "column 'q_other' names no joint of the chain or folded joint" + known);
}

}  // namespace

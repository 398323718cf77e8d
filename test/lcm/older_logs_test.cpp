// Logs written before the status and the truth gained their appended fields (the versions in
// lcmtypes/legacy, as the controller and the plant of those days encoded them): `gravcomp-log
// check` accepts them, and `gravcomp-log csv` writes their values under today's columns, with
// the fields they lack at zero or at their "none" (no hold pair, no payload estimate).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/eventlog.h>

#include <gravcomp_lcm/channels.hpp>
#include <gravcomp_lcm/lcmt_controller_status_before_cables.hpp>
#include <gravcomp_lcm/lcmt_controller_status_before_payload.hpp>
#include <gravcomp_lcm/lcmt_plant_truth_before_cables.hpp>
#include <gravcomp_lcm/lcmt_plant_truth_before_payload.hpp>

#include "lcm_test_util.hpp"

namespace {
namespace ch = gravcomp::channels;
using gravcomp::testing::bytesOf;
using gravcomp::testing::Child;
using gravcomp::testing::writeLog;



// The first row of a CSV, by column name.
std::map<std::string, std::string> firstRow(const std::string& path) {
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::map<std::string, std::string> out;
  std::stringstream h(header), r(row);
  for (std::string name, value; std::getline(h, name, ',') && std::getline(r, value, ',');) out[name] = value;
  return out;
}

template <class Status>
Status status(int k) {
  Status m{};
  m.utime = 1000 * k;
  m.state_utime = 1000 * k;
  m.num_joints = 3;
  m.mode = 2;
  for (int i = 0; i < 3; ++i) {
    m.target[i] = 0.1 * i;
    m.pd[i] = 0.2 + i;
    m.total[i] = 1.5 + i;
  }
  m.gravity[2] = -9.81;
  m.sensor_age = 0.01;
  return m;
}

template <class Truth>
Truth truth(int k) {
  Truth m{};
  m.utime = 1000 * k;
  m.base_orientation[0] = 1.0;
  m.num_joints = 3;
  for (int i = 0; i < 3; ++i) m.hold_torque[i] = 0.7 * i;
  return m;
}

TEST(OlderLogs, StatusAndTruthFromBeforeTheirAppendedFieldsStillRead) {
  const std::string dir = ::testing::TempDir() + "/gravcomp-older-logs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto before_payload = status<gravcomp_lcm::lcmt_controller_status_before_payload>(1);
  before_payload.hold_pair = 4;
  before_payload.hold_side = 1;
  before_payload.estimated_position[1] = 0.25;
  const auto before_cables = status<gravcomp_lcm::lcmt_controller_status_before_cables>(2);
  auto truth_payload = truth<gravcomp_lcm::lcmt_plant_truth_before_payload>(1);
  truth_payload.link_position[2] = 0.4;
  const auto truth_cables = truth<gravcomp_lcm::lcmt_plant_truth_before_cables>(2);
  for (const auto& [name, events] : std::map<std::string, std::vector<std::pair<std::string, std::vector<std::uint8_t>>>>{
           {"payload", {{ch::GRAVCOMP_STATUS, bytesOf(before_payload)}, {ch::GRAVCOMP_TRUTH, bytesOf(truth_payload)}}},
           {"cables", {{ch::GRAVCOMP_STATUS, bytesOf(before_cables)}, {ch::GRAVCOMP_TRUTH, bytesOf(truth_cables)}}}}) {
    SCOPED_TRACE(name);
    const std::string log = dir + "/before_" + name + ".lcmlog", csv = dir + "/csv_" + name;
    writeLog(log, events);
    Child check({GRAVCOMP_LOG_EXE, "check", log}, Child::Pipe, Child::DevNull);
    const std::string said = check.readAll(10000);
    EXPECT_EQ(check.wait(5000), 0) << said;
    Child to_csv({GRAVCOMP_LOG_EXE, "csv", log, csv}, Child::DevNull, Child::DevNull);
    ASSERT_EQ(to_csv.wait(10000), 0);
    auto s = firstRow(csv + "/GRAVCOMP_STATUS.csv");
    EXPECT_EQ(std::stod(s["total_2"]), 3.5);
    EXPECT_EQ(std::stod(s["pd_1"]), 1.2);
    EXPECT_EQ(std::stod(s["gravity_z"]), -9.81);
    EXPECT_EQ(std::stod(s["payload_mass"]), 0.0);
    EXPECT_EQ(std::stod(s["payload_sigma_m"]), -1.0);
    EXPECT_EQ(std::stoi(s["payload_state"]), 0);
    EXPECT_EQ(std::stoi(s["hold_pair"]), name == "payload" ? 4 : -1);
    EXPECT_EQ(std::stod(s["estimated_position_1"]), name == "payload" ? 0.25 : 0.0);
    auto t = firstRow(csv + "/GRAVCOMP_TRUTH.csv");
    EXPECT_EQ(std::stod(t["hold_torque_2"]), 1.4);
    EXPECT_EQ(std::stod(t["link_position_2"]), name == "payload" ? 0.4 : 0.0);
    EXPECT_EQ(std::stoi(t["num_attached"]), 0);
  }
}

}  // namespace

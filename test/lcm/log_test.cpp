// Recording with the real lcm-logger through gravcomp-hub, then gravcomp-log check / csv on the
// log; hand-written logs with malformed events must make `check` fail. The library the command
// runs (gravcomp::logs: the columns, the holds as text) against what the command writes.
#include "lcm_test_util.hpp"

#include <gravcomp_lcm/channels.hpp>
#include "lcm_common.hpp"

#include "gravcomp/logs/holds.hpp"
#include "gravcomp/logs/log_columns.hpp"
#include "gravcomp/types.hpp"

#include <gravcomp_lcm/lcmt_accelerometer.hpp>
#include <gravcomp_lcm/lcmt_controller_status.hpp>
#include <gravcomp_lcm/lcmt_gyro.hpp>
#include <gravcomp_lcm/lcmt_joint_state.hpp>
#include <gravcomp_lcm/lcmt_plant_truth.hpp>
#include <gravcomp_lcm/lcmt_robot_description.hpp>
#include <gravcomp_lcm/lcmt_torque_command.hpp>
#include <lcm/eventlog.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace {

using namespace gravcomp::testing;
namespace ch = gravcomp::channels;
using namespace gravcomp_lcm;

// A fresh directory in the test's own temporary directory (TMPDIR, through googletest's TempDir():
// test_main.cpp makes one per test process), removed with everything in it at the end.
struct TempDir {
  std::string path;
  TempDir() {
    std::string tmpl = ::testing::TempDir() + "/gravcomp-lcm-test-XXXXXX";
    if (mkdtemp(tmpl.data())) path = tmpl;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path.empty()) std::filesystem::remove_all(path, ignored);
  }
};

struct RunResult {
  int status = -1;
  std::string out;
};

RunResult run(const std::vector<std::string>& args) {
  Child c(args, Child::Pipe, Child::DevNull);
  RunResult r;
  r.out = c.readAll(10000);
  r.status = c.wait(5000);
  return r;
}

// "  CHANNEL  TYPE  EVENTS  MALFORMED" rows of `gravcomp-log check`.
std::map<std::string, std::pair<long, long>> counts(const std::string& out) {
  std::map<std::string, std::pair<long, long>> m;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string channel, type;
    long events = 0, malformed = 0;
    if (line.rfind("  GRAVCOMP_", 0) == 0 && (l >> channel >> type >> events >> malformed)) m[channel] = {events, malformed};
  }
  return m;
}

// Events on channels starting with `prefix` that LCM's reader finds in the log so far.
std::int64_t countEvents(const std::string& path, const std::string& prefix) {
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  if (!log) return 0;
  std::int64_t n = 0;
  while (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(log)) {
    n += std::string(e->channel).rfind(prefix, 0) == 0;
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(log);
  return n;
}


using Event = std::pair<std::string, std::vector<std::uint8_t>>;


// One message of every type, sane, with `n` joints.
lcmt_joint_state joints(int k, int n = 3) {
  lcmt_joint_state m{};
  m.utime = 1000 * k;
  m.num_joints = n;
  for (int i = 0; i < n; ++i) {
    m.position[i] = 0.1 * k + i;
    m.velocity[i] = -0.01 * k;
    m.torque[i] = 0.5 * i;
  }
  return m;
}
lcmt_accelerometer accel(int k) {
  lcmt_accelerometer m{};
  m.utime = 1000 * k;
  m.specific_force[0] = 0.01 * k;
  m.specific_force[2] = 9.81;
  m.magnitude = std::hypot(m.specific_force[0], 9.81);
  return m;
}
lcmt_gyro gyro(int k) {
  lcmt_gyro m{};
  m.utime = 1000 * k;
  m.angular_velocity[1] = 0.2 * k;
  return m;
}
lcmt_torque_command command(int k) {
  lcmt_torque_command m{};
  m.utime = 1000 * k + 1;
  m.state_utime = 1000 * k;
  m.num_joints = 3;
  m.torque[0] = 1.5 * k;
  return m;
}
lcmt_controller_status status(int k) {
  lcmt_controller_status m{};
  m.utime = 1000 * k + 2;
  m.state_utime = 1000 * k;
  m.mode = lcmt_controller_status::MODE_PD_DG;
  m.num_joints = 3;
  for (int i = 0; i < 3; ++i) {
    m.position_error[i] = 1e-3 * (k + i);
    m.pd[i] = 0.1 * i;
    m.sg[i] = 0.2 * i;
    m.dg[i] = 0.3 * i;
    m.exact[i] = 0.4 * i;
    m.total[i] = m.pd[i] + m.dg[i];
  }
  m.gravity[2] = -9.81;
  m.sensor_age = -1;
  return m;
}
lcmt_plant_truth truth(int k) {
  lcmt_plant_truth m{};
  m.utime = 1000 * k;
  m.base_orientation[0] = 1;
  m.num_joints = 3;
  m.hold_torque[1] = 0.25 * k;
  return m;
}
lcmt_robot_description description() {
  lcmt_robot_description m;
  m.utime = 5;
  m.robot_name = "raven_left";
  m.base_frame = "B";
  m.num_joints = 3;
  m.joint_names = {"shoulder", "elbow", "insertion"};
  return m;
}

std::vector<Event> oneOfEach() {
  return {{ch::GRAVCOMP_JOINT_STATE, bytesOf(joints(1))}, {ch::GRAVCOMP_ACCEL, bytesOf(accel(1))},
          {ch::GRAVCOMP_GYRO, bytesOf(gyro(1))},          {ch::GRAVCOMP_COMMAND, bytesOf(command(1))},
          {ch::GRAVCOMP_STATUS, bytesOf(status(1))},      {ch::GRAVCOMP_TRUTH, bytesOf(truth(1))},
          {ch::GRAVCOMP_DESCRIPTION, bytesOf(description())}};
}

std::size_t lineCount(const std::string& path) {
  std::ifstream f(path);
  std::size_t n = 0;
  for (std::string line; std::getline(f, line);) ++n;
  return n;
}

std::string firstLine(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

// ---- a real recording ------------------------------------------------------------------------------------

TEST(LcmLog, RecordWithLcmLoggerThenCheckAndCsv) {
  if (std::string(LCM_LOGGER_EXE).empty()) GTEST_SKIP() << "lcm-logger not found at configure time";
  TempDir dir;
  ASSERT_FALSE(dir.path.empty());
  const std::string file = dir.path + "/run.lcmlog";
  HubProcess hub = startHub({"--verbose"}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  Child logger({LCM_LOGGER_EXE, "--lcm-url=" + hub.url(), "-f", "-q", "--flush-interval=10", file}, Child::DevNull,
               Child::DevNull);
  ASSERT_TRUE(logger.started());
  ASSERT_TRUE(hub.child->waitForErr("subscribed to \".*\"", 5000)) << "lcm-logger did not subscribe";

  auto lcm = gravcomp::apps::openLcm(hub.url());
  const std::map<std::string, int> expected = {
      {ch::GRAVCOMP_JOINT_STATE, 7}, {ch::GRAVCOMP_ACCEL, 6}, {ch::GRAVCOMP_GYRO, 5},     {ch::GRAVCOMP_COMMAND, 7},
      {ch::GRAVCOMP_STATUS, 4},      {ch::GRAVCOMP_TRUTH, 3}, {ch::GRAVCOMP_DESCRIPTION, 1}};
  int total = 0;
  for (int k = 0; k < 7; ++k) {
    const auto js = joints(k);
    lcm->publish(ch::GRAVCOMP_JOINT_STATE, &js);
    if (k < 6) {
      const auto a = accel(k);
      lcm->publish(ch::GRAVCOMP_ACCEL, &a);
    }
    if (k < 5) {
      const auto g = gyro(k);
      lcm->publish(ch::GRAVCOMP_GYRO, &g);
    }
    const auto c = command(k);
    lcm->publish(ch::GRAVCOMP_COMMAND, &c);
    if (k < 4) {
      const auto s = status(k);
      lcm->publish(ch::GRAVCOMP_STATUS, &s);
    }
    if (k < 3) {
      const auto t = truth(k);
      lcm->publish(ch::GRAVCOMP_TRUTH, &t);
    }
    if (k == 0) {
      const auto d = description();
      lcm->publish(ch::GRAVCOMP_DESCRIPTION, &d);
    }
  }
  for (const auto& [c, n] : expected) total += n;
  // Stop the logger only once every message is in the file. It flushes its file only when it
  // writes an event (at most every --flush-interval ms), so keep it writing: filler messages on a
  // channel of no gravcomp type, which `check` must report as unknown, not as malformed.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  const std::uint8_t filler = 0;
  while (countEvents(file, "GRAVCOMP_") < total && std::chrono::steady_clock::now() < end) {
    lcm->publish("TEST_FILLER", &filler, 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }
  ASSERT_EQ(countEvents(file, "GRAVCOMP_"), total);
  EXPECT_EQ(logger.signalAndWait(SIGINT, 3000), 0);

  const RunResult check = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(check.status, 0) << check.out;
  EXPECT_NE(check.out.find("TEST_FILLER"), std::string::npos) << check.out;
  const auto got = counts(check.out);
  for (const auto& [c, n] : expected) {
    ASSERT_TRUE(got.count(c)) << c << "\n" << check.out;
    EXPECT_EQ(got.at(c).first, n) << c;
    EXPECT_EQ(got.at(c).second, 0) << c;
  }

  const std::string csvDir = dir.path + "/csv";
  const RunResult csv = run({GRAVCOMP_LOG_EXE, "csv", file, csvDir});
  EXPECT_EQ(csv.status, 0) << csv.out;
  for (const auto& [c, n] : expected)
    EXPECT_EQ(lineCount(csvDir + "/" + c + ".csv"), static_cast<std::size_t>(n) + 1) << c;
  EXPECT_EQ(firstLine(csvDir + "/GRAVCOMP_JOINT_STATE.csv"),
            "t,utime,num_joints,position_0,position_1,position_2,velocity_0,velocity_1,velocity_2,"
            "torque_0,torque_1,torque_2,run_id");
  EXPECT_EQ(firstLine(csvDir + "/GRAVCOMP_ACCEL.csv"),
            "t,utime,sensor_id,specific_force_x,specific_force_y,specific_force_z,magnitude");
  EXPECT_EQ(firstLine(csvDir + "/GRAVCOMP_DESCRIPTION.csv"),
            "t,utime,robot_name,base_frame,num_joints,joint_name_0,joint_name_1,joint_name_2");

  // The plots, if Debian's matplotlib is there (the script must not need anything else).
  struct stat st {};
  if (stat("/usr/bin/python3", &st) == 0 && run({"/usr/bin/python3", "-c", "import matplotlib"}).status == 0) {
    const RunResult plot = run({"/usr/bin/python3", GRAVCOMP_SOURCE_DIR "/scripts/plot_log.py", csvDir});
    EXPECT_EQ(plot.status, 0) << plot.out;
    for (const char* png : {"joint_errors.png", "torque_terms.png", "accelerometer.png", "hold_torque.png"})
      EXPECT_EQ(stat((csvDir + "/" + png).c_str(), &st), 0) << png << "\n" << plot.out;
  }
}

// ---- hand-written logs ---------------------------------------------------------------------------------

TEST(LcmLog, CheckAcceptsAGoodLogAndReportsUnknownChannels) {
  TempDir dir;
  const std::string file = dir.path + "/good.lcmlog";
  auto events = oneOfEach();
  events.push_back({"SOMEONE_ELSE", {1, 2, 3}});
  // A NaN beyond num_joints is not used, so it is fine.
  auto js = joints(2, 2);
  js.position[5] = std::numeric_limits<double>::quiet_NaN();
  events.push_back({ch::GRAVCOMP_JOINT_STATE, bytesOf(js)});
  writeLog(file, events);
  const RunResult r = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(counts(r.out)[ch::GRAVCOMP_JOINT_STATE], std::make_pair(2L, 0L)) << r.out;
  EXPECT_NE(r.out.find("SOMEONE_ELSE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown channel"), std::string::npos) << r.out;
}

TEST(LcmLog, CheckFailsOnAGarbagePayload) {
  TempDir dir;
  const std::string file = dir.path + "/garbage.lcmlog";
  auto events = oneOfEach();
  std::vector<std::uint8_t> garbage(300);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 37 + 11);
  events.push_back({ch::GRAVCOMP_JOINT_STATE, garbage});
  writeLog(file, events);
  const RunResult r = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(counts(r.out)[ch::GRAVCOMP_JOINT_STATE], std::make_pair(2L, 1L)) << r.out;
  EXPECT_NE(r.out.find("MALFORMED"), std::string::npos) << r.out;
}

TEST(LcmLog, CheckFailsOnBadContents) {
  struct Case {
    const char* what;
    Event event;
  };
  auto tooMany = joints(1);
  tooMany.num_joints = 17;
  auto negative = command(1);
  negative.num_joints = -1;
  auto nan = joints(1);
  nan.velocity[2] = std::numeric_limits<double>::quiet_NaN();
  auto inf = accel(1);
  inf.magnitude = std::numeric_limits<double>::infinity();
  auto nanGravity = status(1);
  nanGravity.gravity[1] = std::nan("");
  auto nanTruth = truth(1);
  nanTruth.base_orientation[3] = -std::numeric_limits<double>::infinity();
  auto extraByte = bytesOf(gyro(1));
  extraByte.push_back(0);
  auto wrongType = bytesOf(gyro(1));
  auto hugeDescription = bytesOf(description());
  // num_joints of the description sits after hash, utime and two strings.
  const std::size_t at = 8 + 8 + 4 + std::string("raven_left").size() + 1 + 4 + 2;
  hugeDescription[at] = 0x7f;
  const std::vector<Case> cases = {
      {"num_joints 17", {ch::GRAVCOMP_JOINT_STATE, bytesOf(tooMany)}},
      {"num_joints -1", {ch::GRAVCOMP_COMMAND, bytesOf(negative)}},
      {"NaN velocity", {ch::GRAVCOMP_JOINT_STATE, bytesOf(nan)}},
      {"infinite magnitude", {ch::GRAVCOMP_ACCEL, bytesOf(inf)}},
      {"NaN gravity", {ch::GRAVCOMP_STATUS, bytesOf(nanGravity)}},
      {"-inf quaternion", {ch::GRAVCOMP_TRUTH, bytesOf(nanTruth)}},
      {"a byte too many", {ch::GRAVCOMP_GYRO, extraByte}},
      {"a gyro on the joint state channel", {ch::GRAVCOMP_JOINT_STATE, wrongType}},
      {"a description with 2^31 joints", {ch::GRAVCOMP_DESCRIPTION, hugeDescription}},
      {"an empty payload", {ch::GRAVCOMP_STATUS, {}}},
  };
  TempDir dir;
  for (const auto& c : cases) {
    const std::string file = dir.path + "/bad.lcmlog";
    auto events = oneOfEach();
    events.push_back(c.event);
    writeLog(file, events);
    const RunResult r = run({GRAVCOMP_LOG_EXE, "check", file});
    EXPECT_EQ(r.status, 1) << c.what << "\n" << r.out;
    EXPECT_EQ(counts(r.out)[c.event.first].second, 1) << c.what << "\n" << r.out;
  }
}

TEST(LcmLog, CheckFailsOnBrokenFraming) {
  TempDir dir;
  const std::string file = dir.path + "/framing.lcmlog";
  writeLog(file, oneOfEach());
  std::string bytes;
  {
    std::ifstream f(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  const auto write = [&](const std::string& b) {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f << b;
  };
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "check", file}).status, 0);
  // The last event cut short, as a logger killed mid-write leaves it: a warning, not corruption.
  write(bytes.substr(0, bytes.size() - 5));
  RunResult r = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("WARNING: the log ends in a partial event"), std::string::npos) << r.out;
  write(bytes + std::string("\xED\xA1", 2));  // the first bytes of a next header
  r = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("start of an event header"), std::string::npos) << r.out;
  const std::size_t second = bytes.find("\xED\xA1\xDA\x01", 4);
  ASSERT_NE(second, std::string::npos);
  write(bytes.substr(0, second) + "junk!" + bytes.substr(second));  // garbage between events
  r = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("5 bytes that are not an event"), std::string::npos) << r.out;
  EXPECT_EQ(counts(r.out)[ch::GRAVCOMP_DESCRIPTION].first, 1) << "reading goes on after the junk\n" << r.out;
  write(bytes + "xy");  // trailing bytes
  r = run({GRAVCOMP_LOG_EXE, "check", file});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "check", dir.path + "/missing.lcmlog"}).status, 2);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "frobnicate"}).status, 2);
}

// ---- gravcomp-log holds -----------------------------------------------------------------------------

// 10 s of a 3-joint arm at 1 kHz: moving, still (settling, holding, a move starting), moving, still
// while the base turns, a still stretch too short, moving, then still across a restart.
std::vector<Event> holdsLog(bool with_description) {
  std::vector<Event> events;
  if (with_description) {
    lcmt_robot_description d = description();
    d.num_joints = 3;
    d.joint_names = {"a", "b", "c"};
    events.emplace_back(ch::GRAVCOMP_DESCRIPTION, bytesOf(d));
  }
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 1e-3;
    const bool still = (t >= 1 && t < 3) || (t >= 4 && t < 6) || (t >= 6.5 && t < 6.8) || t >= 7;
    lcmt_joint_state m{};
    m.utime = 1000 * k;
    m.run_id = t < 8.5 ? 11 : 12;
    m.num_joints = 3;
    for (int i = 0; i < 3; ++i) {
      m.position[i] = still ? (t < 7 ? 0.1 * (i + 1) : -0.2 * (i + 1)) : 0.5;
      m.velocity[i] = still ? 0.001 * (i % 2 ? -1 : 1) : 0.1;
      m.torque[i] = t < 7 ? i + 1.0 : 2.0 * (i + 1);
      if (t >= 1 && t < 1.4) m.torque[i] = 5.0;    // settling
      if (t >= 2.95 && t < 3) m.torque[i] = 9.0;   // a move starting
    }
    events.emplace_back(ch::GRAVCOMP_JOINT_STATE, bytesOf(m));
    lcmt_torque_command c{};  // what a controller asked for: ten times the applied torque
    c.utime = m.utime + 100;
    c.state_utime = m.utime;
    c.run_id = m.run_id;
    c.num_joints = 3;
    for (int i = 0; i < 3; ++i) c.torque[i] = 10.0 * m.torque[i];
    events.emplace_back(ch::GRAVCOMP_COMMAND, bytesOf(c));
    // The controller's status: its link estimate 0.01 (i + 1) above the state, and the identify
    // target's hold (pair 0 from below in the first stretch, pair 1 from above from 7 s).
    gravcomp_lcm::lcmt_controller_status st{};
    st.utime = m.utime + 100;
    st.state_utime = m.utime;
    st.num_joints = 3;
    for (int i = 0; i < 3; ++i) st.estimated_position[i] = m.position[i] + 0.01 * (i + 1);
    st.hold_pair = t >= 1 && t < 3 ? 0 : (t >= 7 ? 1 : -1);
    st.hold_side = t >= 1 && t < 3 ? -1 : (t >= 7 ? 1 : 0);
    events.emplace_back(ch::GRAVCOMP_STATUS, bytesOf(st));
    if (k % 10 == 0) {
      lcmt_accelerometer a{};
      a.utime = m.utime;
      a.specific_force[0] = t < 7 ? 0.1 : 1.0;
      a.specific_force[1] = 0.2;
      a.specific_force[2] = t < 7 ? 9.8 : 9.7;
      events.emplace_back(ch::GRAVCOMP_ACCEL, bytesOf(a));
      lcmt_accelerometer on_link = a;  // a second sensor, on a link: not the base's
      on_link.sensor_id = 3;
      on_link.specific_force[0] = 5.0;
      on_link.specific_force[1] = -3.0;
      on_link.specific_force[2] = 2.0;
      events.emplace_back(ch::GRAVCOMP_ACCEL, bytesOf(on_link));
      lcmt_gyro g{};
      g.utime = m.utime;
      g.angular_velocity[1] = (t >= 4 && t < 6) ? 0.1 : 0.0;
      events.emplace_back(ch::GRAVCOMP_GYRO, bytesOf(g));
    }
  }
  return events;
}

std::vector<std::vector<double>> csvRows(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST(LcmLog, HoldsAreTheStillStretchesTrimmedAndAveraged) {
  TempDir dir;
  ASSERT_FALSE(dir.path.empty());
  const std::string file = dir.path + "/holds.lcmlog";
  writeLog(file, holdsLog(true));
  const RunResult r = run({GRAVCOMP_LOG_EXE, "holds", file});
  ASSERT_EQ(r.status, 0) << r.out;
  std::string header;
  const auto rows = csvRows(r.out, header);
  EXPECT_EQ(header, "q_a,q_b,q_c,tau_a,tau_b,tau_c,f_x,f_y,f_z,t_start,t_end,states,readings,pair,side");
  // [1, 3) less 0.5 s settling and 0.1 s at the end; [7, 8.5) and [8.5, 10) apart (a restart); the
  // stretch while the base turns and the one too short are not holds.
  ASSERT_EQ(rows.size(), 3u) << r.out;
  const double q[3][3] = {{0.1, 0.2, 0.3}, {-0.2, -0.4, -0.6}, {-0.2, -0.4, -0.6}};
  const double tau[3][3] = {{1, 2, 3}, {2, 4, 6}, {2, 4, 6}};
  const double f[3][3] = {{0.1, 0.2, 9.8}, {1.0, 0.2, 9.7}, {1.0, 0.2, 9.7}};
  const double start[3] = {1.5, 7.5, 9.0};
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(rows[k].size(), 15u);
    EXPECT_EQ(rows[k][13], k == 0 ? 0.0 : 1.0) << "pair";
    EXPECT_EQ(rows[k][14], k == 0 ? -1.0 : 1.0) << "side";
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(rows[k][static_cast<std::size_t>(i)], q[k][i], 1e-12) << k;
      EXPECT_NEAR(rows[k][static_cast<std::size_t>(3 + i)], tau[k][i], 1e-12) << k;
      EXPECT_NEAR(rows[k][static_cast<std::size_t>(6 + i)], f[k][i], 1e-12) << k;
    }
    EXPECT_NEAR(rows[k][9], start[k], 1e-9) << k;
  }
  EXPECT_NEAR(rows[0][10], 2.899, 1e-9);
  // The commands instead of the applied torques.
  const RunResult commanded = run({GRAVCOMP_LOG_EXE, "holds", file, "--torque", "command"});
  ASSERT_EQ(commanded.status, 0);
  const auto command_rows = csvRows(commanded.out, header);
  ASSERT_EQ(command_rows.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(command_rows[0][static_cast<std::size_t>(3 + i)], 10.0 * tau[0][i], 1e-9);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--torque", "wished"}).status, 2);
  // The controller's link estimate as the positions.
  const RunResult estimated = run({GRAVCOMP_LOG_EXE, "holds", file, "--positions", "estimate"});
  ASSERT_EQ(estimated.status, 0);
  const auto estimated_rows = csvRows(estimated.out, header);
  ASSERT_EQ(estimated_rows.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(estimated_rows[0][static_cast<std::size_t>(i)], q[0][i] + 0.01 * (i + 1), 1e-12);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--positions", "guessed"}).status, 2);
  // The link's sensor, asked for by its id, instead of the base's.
  const RunResult linked = run({GRAVCOMP_LOG_EXE, "holds", file, "--accel-sensor-id", "3"});
  ASSERT_EQ(linked.status, 0);
  const auto linked_rows = csvRows(linked.out, header);
  ASSERT_EQ(linked_rows.size(), 3u);
  EXPECT_EQ(linked_rows[0][6], 5.0);
  EXPECT_EQ(linked_rows[0][8], 2.0);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--accel-sensor-id", "1.5"}).status, 2);
  // Stricter options: a longer settling leaves the short stretches out.
  const RunResult strict = run({GRAVCOMP_LOG_EXE, "holds", file, "--settle", "1.0", "--min-duration", "0.5"});
  EXPECT_EQ(csvRows(strict.out, header).size(), 1u) << strict.out;
}

TEST(LcmLog, HoldsNeedJointNames) {
  TempDir dir;
  ASSERT_FALSE(dir.path.empty());
  const std::string file = dir.path + "/nameless.lcmlog";
  writeLog(file, holdsLog(false));
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file}).status, 2);
  const RunResult named = run({GRAVCOMP_LOG_EXE, "holds", file, "--joint-names", "x,y,z"});
  EXPECT_EQ(named.status, 0);
  EXPECT_EQ(named.out.rfind("q_x,q_y,q_z,tau_x,tau_y,tau_z,f_x", 0), 0u) << named.out;
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--joint-names", "x,y"}).status, 2);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--joint-names", "x,x,z"}).status, 2);     // no two alike
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--joint-names", "x,\"y\",z"}).status, 2);  // no quotes in a column
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--settle", "1e300"}).status, 2);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", file, "--settle", "-1"}).status, 2);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds", dir.path + "/missing.lcmlog"}).status, 2);
  EXPECT_EQ(run({GRAVCOMP_LOG_EXE, "holds"}).status, 2);
}

}  // namespace

// ---- the library (gravcomp::logs) against the command ----------------------------------------------

namespace {

// Its stdout and stderr, and its exit status.
struct FullRun {
  int status = -1;
  std::string out, err;
};
FullRun runKeepingStderr(const std::vector<std::string>& args) {
  Child c(args, Child::Pipe, Child::Pipe);
  FullRun r;
  r.out = c.readAll(10000);
  while (auto line = c.readErrLine(2000)) r.err += *line + "\n";
  r.status = c.wait(5000);
  return r;
}

// A CSV line's fields, quotes kept (gravcomp-log csv quotes strings; none here holds a comma).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    out.push_back(line.substr(start, comma - start));
  out.push_back(line.substr(start));
  return out;
}

// What gravcomp-log csv writes for a cell of `column`, row `r`.
std::string csvCell(const gravcomp::logs::Column& column, std::size_t r) {
  using gravcomp::logs::CellKind;
  if (column.kind == CellKind::Integer) return std::to_string(column.integers.at(r));
  if (column.kind == CellKind::Text) return column.texts.at(r).empty() ? "" : "\"" + column.texts.at(r) + "\"";
  const double x = column.reals.at(r);
  if (std::isnan(x)) return "";
  char text[40];
  std::snprintf(text, sizeof text, column.name == "t" ? "%.6f" : "%.17g", x);
  return text;
}

}  // namespace

TEST(LogsLibrary, ColumnsAreTheNumbersTheCsvCommandWrites) {
  TempDir dir;
  const std::string file = dir.path + "/columns.lcmlog";
  auto events = oneOfEach();
  events.push_back({ch::GRAVCOMP_JOINT_STATE, bytesOf(joints(2, 5))});  // wider: 5 joint columns, NaN past 3
  events.push_back({ch::GRAVCOMP_ACCEL, {1, 2, 3}});                     // malformed: left out
  events.push_back({"SOMEONE_ELSE", {1, 2, 3}});
  lcmt_robot_description two = description();
  two.num_joints = 2;
  two.joint_names = {"a", "b"};
  events.push_back({ch::GRAVCOMP_DESCRIPTION, bytesOf(two)});
  writeLog(file, events);
  const std::string csvDir = dir.path + "/csv";
  ASSERT_EQ(run({GRAVCOMP_LOG_EXE, "csv", file, csvDir}).status, 1);  // the malformed event

  const gravcomp::logs::LogColumns log = gravcomp::logs::readLogColumns(file);
  EXPECT_EQ(log.events, static_cast<std::int64_t>(events.size()));
  ASSERT_EQ(log.problems.size(), 1u);
  EXPECT_NE(log.problems[0].find("on GRAVCOMP_ACCEL"), std::string::npos) << log.problems[0];
  EXPECT_EQ(log.unknown.at("SOMEONE_ELSE"), 1);
  ASSERT_EQ(log.channels.size(), 7u);
  for (const auto& [channel, table] : log.channels) {
    std::ifstream in(csvDir + "/" + channel + ".csv");
    std::string line;
    ASSERT_TRUE(std::getline(in, line)) << channel;
    std::vector<std::string> names;
    for (const auto& column : table.columns)
      if (column.name != "timestamp") names.push_back(column.name);
    EXPECT_EQ(csvFields(line), names) << channel;
    ASSERT_EQ(table.columns.at(1).name, "timestamp");
    std::size_t r = 0;
    for (; std::getline(in, line); ++r) {
      ASSERT_LT(r, table.rows) << channel;
      std::vector<std::string> cells;
      for (const auto& column : table.columns)
        if (column.name != "timestamp") cells.push_back(csvCell(column, r));
      EXPECT_EQ(csvFields(line), cells) << channel << " row " << r;
      const std::int64_t first_event = 1'700'000'000'001'000;  // writeLog()'s first stamp
      EXPECT_EQ(static_cast<double>(table.columns[1].integers.at(r) - first_event) * 1e-6, table.columns[0].reals.at(r));
    }
    EXPECT_EQ(r, table.rows) << channel;
  }
  EXPECT_EQ(log.channels.at(ch::GRAVCOMP_JOINT_STATE).rows, 2u);
  EXPECT_EQ(log.channels.at(ch::GRAVCOMP_ACCEL).rows, 1u);
  EXPECT_EQ(log.channels.at(ch::GRAVCOMP_DESCRIPTION).type, "lcmt_robot_description");
  EXPECT_THROW(gravcomp::logs::readLogColumns(dir.path + "/missing.lcmlog"), gravcomp::Error);
}

TEST(LogsLibrary, HoldsTextIsWhatTheHoldsCommandWrites) {
  TempDir dir;
  const std::string file = dir.path + "/holds.lcmlog", unnamed = dir.path + "/unnamed.lcmlog";
  writeLog(file, holdsLog(true));
  writeLog(unnamed, holdsLog(false));
  const std::vector<std::vector<std::string>> cases = {
      {file}, {file, "--torque", "command"}, {file, "--settle", "1.0", "--min-duration", "0.5"},
      {file, "--min-duration", "100"},  // no hold: status 1
      {unnamed},                        // no joint names: status 2
      {unnamed, "--joint-names", "x,y,z"}, {dir.path + "/missing.lcmlog"}};
  for (const auto& args : cases) {
    std::vector<std::string> command = {GRAVCOMP_LOG_EXE, "holds"};
    command.insert(command.end(), args.begin(), args.end());
    const FullRun cli = runKeepingStderr(command);
    std::string log;
    const gravcomp::logs::HoldOptions options = gravcomp::logs::parseHoldOptions(args, log);
    const gravcomp::logs::HoldsExtraction library = gravcomp::logs::extractHoldsText(log, options);
    EXPECT_EQ(library.status, cli.status) << args.back();
    EXPECT_EQ(library.csv, cli.out) << args.back();
    EXPECT_EQ(library.summary, cli.err) << args.back();
  }
}

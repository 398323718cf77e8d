// Hub, plant and controller as separate processes over tcpq on loopback.
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "gravcomp_lcm/lcmt_accelerometer.hpp"
#include "gravcomp_lcm/lcmt_controller_status.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"
#include "gravcomp_lcm/lcmt_plant_truth.hpp"
#include "gravcomp_lcm/lcmt_torque_command.hpp"
#include "lcm_common.hpp"
#include "lcm_test_util.hpp"

namespace {
using gravcomp::testing::Child;
using gravcomp::testing::startHub;
using Status = gravcomp_lcm::lcmt_controller_status;

struct Summary {
  double error = -1;  // norm of the per-joint RMS errors
  long ticks = 0, gaps = 0;
  double longest_gap_ms = 0;
  std::string line;
};

Summary parseSummary(const std::string& output) {
  Summary s;
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(R"(summary mode=\S+ ticks=(\d+) samples=\d+ rms_error=\[([^\]]*)\].*gaps=(\d+) longest_gap_ms=([0-9.]+))")))
    return s;
  s.line = m[0];
  s.ticks = std::stol(m[1]);
  std::stringstream errors(m[2]);
  double sum = 0;
  for (std::string item; std::getline(errors, item, ',');) sum += std::stod(item) * std::stod(item);
  s.error = std::sqrt(sum);
  s.gaps = std::stol(m[3]);
  s.longest_gap_ms = std::stod(m[4]);
  return s;
}

std::unique_ptr<Child> startController(const std::string& url, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {GRAVCOMP_CONTROLLER_EXE, "--lcm-url", url};
  args.insert(args.end(), extra.begin(), extra.end());
  auto child = std::make_unique<Child>(args, Child::Pipe, Child::DevNull);
  // It prints its first line after subscribing.
  const auto line = child->readLine(10000);
  EXPECT_TRUE(line && line->find("gravcomp-controller:") != std::string::npos) << (line ? *line : "no output");
  return child;
}

int runPlant(const std::string& url, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {GRAVCOMP_PLANT_EXE, "--lcm-url", url, "--lockstep", "--wait-limit", "20"};
  args.insert(args.end(), extra.begin(), extra.end());
  Child plant(args, Child::DevNull, Child::Inherit);
  return plant.wait(120000);
}

// A hub, a controller and a lockstep plant with these arguments; the controller's summary.
Summary controlledRun(const std::vector<std::string>& controller_args, const std::vector<std::string>& plant_args) {
  auto hub = startHub();
  EXPECT_GT(hub.port, 0);
  auto controller = startController(hub.url(), controller_args);
  EXPECT_EQ(runPlant(hub.url(), plant_args), 0);
  controller->signalAndWait(SIGINT, 10000);
  return parseSummary(controller->readAll(5000));
}

Summary steadyError(const std::string& mode) {
  return controlledRun({"--mode", mode, "--settle", "1.5"}, {"--motion", "tilt axis=y deg=20", "--duration", "2.5"});
}

TEST(AppsEndToEnd, OnATiltedBaseDgHoldsFarBetterThanSgAndPd) {
  const Summary pd = steadyError("pd"), sg = steadyError("pd+sg"), dg = steadyError("pd+dg");
  ASSERT_GT(pd.error, 0) << pd.line;
  ASSERT_GE(sg.error, 0) << sg.line;
  ASSERT_GE(dg.error, 0) << dg.line;
  EXPECT_EQ(pd.ticks, 2500);  // every state computed once (a repeated state is answered, not recomputed)
  EXPECT_EQ(dg.ticks, 2500);
  // Margins relative to PD's steady-state error on a 20 deg tilt: PD+DG below 5 % of it (it is
  // essentially zero: DG is exact on a static tilt), PD+SG below PD but far above PD+DG.
  EXPECT_LT(dg.error, 0.05 * pd.error) << "PD " << pd.error << ", PD+DG " << dg.error;
  EXPECT_LT(dg.error, 0.05 * sg.error) << "PD+SG " << sg.error << ", PD+DG " << dg.error;
  EXPECT_LT(sg.error, pd.error);
  std::printf("steady-state RMS joint error on a 20 deg tilt: PD %.3g, PD+SG %.3g (%.0f %% of PD), PD+DG %.3g (%.2g %% of PD)\n",
              pd.error, sg.error, 100 * sg.error / pd.error, dg.error, 100 * dg.error / pd.error);
}

TEST(AppsEndToEnd, AKilledAndRestartedPlantIsAGapNotACrash) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto controller = startController(hub.url(), {"--mode", "pd+dg", "--gap-limit", "0.05"});
  {
    Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--lockstep"}, Child::DevNull, Child::DevNull);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    ASSERT_TRUE(plant.running());
    kill(plant.pid(), SIGKILL);
    plant.wait(5000);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_TRUE(controller->running());
  EXPECT_EQ(runPlant(hub.url(), {"--duration", "0.3"}), 0);
  EXPECT_EQ(controller->signalAndWait(SIGINT, 10000), 0);
  const Summary s = parseSummary(controller->readAll(5000));
  EXPECT_GE(s.gaps, 1) << s.line;
  EXPECT_GE(s.longest_gap_ms, 300.0) << s.line;
  EXPECT_GE(s.ticks, 300) << s.line;
}

TEST(AppsEndToEnd, BadMessagesAreRejectedAndCounted) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto controller = startController(hub.url(), {"--mode", "pd+dg"});
  auto connection = gravcomp::apps::openLcm(hub.url());  // TCP_NODELAY, as the apps do
  lcm::LCM& lcm = *connection;
  gravcomp::testing::Recorder recorder;
  lcm.subscribe("GRAVCOMP_STATUS", &gravcomp::testing::Recorder::onMessage, &recorder);
  lcm.subscribe("GRAVCOMP_COMMAND", &gravcomp::testing::Recorder::onMessage, &recorder);
  ASSERT_TRUE(gravcomp::testing::syncWithHub(lcm));

  const unsigned char garbage[7] = {1, 2, 3, 4, 5, 6, 7};
  lcm.publish("GRAVCOMP_JOINT_STATE", garbage, sizeof garbage);
  gravcomp_lcm::lcmt_joint_state wrong{};
  wrong.num_joints = 5;
  lcm.publish("GRAVCOMP_JOINT_STATE", &wrong);
  gravcomp_lcm::lcmt_accelerometer nan{}, huge{};
  nan.specific_force[2] = std::nan("");
  huge.specific_force[2] = 1e4;
  for (int k = 0; k < 30; ++k) lcm.publish("GRAVCOMP_ACCEL", &nan);  // a burst: every one counts
  lcm.publish("GRAVCOMP_ACCEL", garbage, sizeof garbage);
  lcm.publish("GRAVCOMP_GYRO", garbage, sizeof garbage);
  gravcomp::testing::pumpFor(lcm, 50);
  gravcomp_lcm::lcmt_joint_state good{};
  good.num_joints = 3;
  good.position[0] = 0.5;
  good.position[1] = 1.5;
  good.position[2] = 0.4;
  for (int k = 0; k < 20; ++k) {
    good.utime = 1000 * k;
    if (k == 10) lcm.publish("GRAVCOMP_ACCEL", &huge);
    lcm.publish("GRAVCOMP_JOINT_STATE", &good);
    gravcomp::testing::pumpFor(lcm, 10);
  }
  Status last{};
  const bool counted = gravcomp::testing::pumpUntil(lcm, [&] {
    for (const auto& r : recorder.got)
      if (r.channel == "GRAVCOMP_STATUS" && last.decode(r.data.data(), 0, static_cast<int>(r.data.size())) > 0 &&
          last.rejected_size >= 4 && last.rejected_nan >= 30 && last.rejected_range >= 1)
        return true;
    return false;
  }, 5000);
  gravcomp::testing::pumpFor(lcm, 300);  // the last commands
  EXPECT_TRUE(counted) << "rejected: size " << last.rejected_size << ", nan " << last.rejected_nan << ", range " << last.rejected_range;
  int commands = 0;
  for (const auto& r : recorder.got) {

    if (r.channel != "GRAVCOMP_COMMAND") continue;
    gravcomp_lcm::lcmt_torque_command command{};
    ASSERT_GT(command.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
    ++commands;
    EXPECT_EQ(command.num_joints, 3);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(command.torque[i]));
    EXPECT_EQ(command.state_utime % 1000, 0);  // only answers to the good states

  }
  EXPECT_GE(commands, 5);  // the hand-off keeps the newest state, so a loaded machine may merge a few
  EXPECT_EQ(controller->signalAndWait(SIGINT, 10000), 0);
}

TEST(AppsEndToEnd, AMissingHubIsAClearErrorNotAnAbort) {
  int port = 0;
  {
    auto hub = startHub();
    port = hub.port;
    hub.child->signalAndWait(SIGTERM, 5000);
  }
  ASSERT_GT(port, 0);
  const std::string url = "tcpq://127.0.0.1:" + std::to_string(port);
  for (const char* exe : {GRAVCOMP_CONTROLLER_EXE, GRAVCOMP_PLANT_EXE}) {
    Child app({exe, "--lcm-url", url}, Child::DevNull, Child::Pipe);
    EXPECT_TRUE(app.waitForErr("cannot reach the LCM hub", 20000)) << exe;
    EXPECT_EQ(app.wait(20000), 2) << exe;
  }
}
}  // namespace

namespace {
TEST(AppsEndToEnd, ALoggedRunOfTheAppsDecodesOnEveryChannel) {
  if (std::string(LCM_LOGGER_EXE).empty()) GTEST_SKIP() << "lcm-logger not found at configure time";
  auto hub = startHub({"--verbose"}, Child::Pipe);
  ASSERT_GT(hub.port, 0);
  const std::string log = ::testing::TempDir() + "/apps_run.lcmlog";
  std::remove(log.c_str());
  Child logger({LCM_LOGGER_EXE, "--lcm-url=" + hub.url(), "-f", log}, Child::DevNull, Child::DevNull);
  ASSERT_TRUE(hub.child->waitForErr("subscribe", 5000)) << "lcm-logger did not subscribe";
  auto controller = startController(hub.url(), {"--mode", "pd+exact", "--target", "cartesian"});
  EXPECT_EQ(runPlant(hub.url(), {"--motion", "ship", "--duration", "1.2", "--truth-rate", "50"}), 0);
  controller->signalAndWait(SIGINT, 10000);
  logger.signalAndWait(SIGINT, 10000);
  Child check({GRAVCOMP_LOG_EXE, "check", log}, Child::Pipe, Child::Pipe);
  const std::string report = check.readAll(20000);
  EXPECT_EQ(check.wait(20000), 0) << report;
  for (const char* channel : {"GRAVCOMP_JOINT_STATE", "GRAVCOMP_ACCEL", "GRAVCOMP_GYRO", "GRAVCOMP_COMMAND", "GRAVCOMP_STATUS",
                              "GRAVCOMP_TRUTH", "GRAVCOMP_DESCRIPTION"})
    EXPECT_NE(report.find(channel), std::string::npos) << channel << " missing from\n" << report;
}
}  // namespace

#include "random_urdf.hpp"

namespace {
TEST(AppsEndToEnd, LosingTheHubStopsBothAppsWithAClearError) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  Child controller({GRAVCOMP_CONTROLLER_EXE, "--lcm-url", hub.url()}, Child::DevNull, Child::Pipe);
  Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--lockstep"}, Child::DevNull, Child::Pipe);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ASSERT_TRUE(controller.running());
  ASSERT_TRUE(plant.running());
  kill(hub.child->pid(), SIGKILL);
  EXPECT_TRUE(controller.waitForErr("lost the LCM hub", 10000));
  EXPECT_EQ(controller.wait(10000), 2);  // not an abort (134)
  EXPECT_TRUE(plant.waitForErr("lost the LCM hub", 10000));
  EXPECT_EQ(plant.wait(10000), 2);
}

TEST(AppsEndToEnd, AMismatchedControllerMakesTheLockstepPlantGiveUpNotHang) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  gravcomp::testing::RandomUrdfGenerator generator(2);
  const std::string urdf = gravcomp::testing::RandomUrdfGenerator::write(generator.make(2), ::testing::TempDir() + "/two_joints.urdf");
  Child controller({GRAVCOMP_CONTROLLER_EXE, "--lcm-url", hub.url(), "--urdf", urdf, "--max-torque", "10,10"}, Child::Pipe, Child::Pipe);
  ASSERT_TRUE(controller.readLine(10000));
  Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--lockstep", "--wait-limit", "1"}, Child::DevNull, Child::Pipe);
  EXPECT_TRUE(plant.waitForErr("no command", 15000));
  EXPECT_EQ(plant.wait(5000), 2);
  EXPECT_TRUE(controller.waitForErr("rejecting joint states with 3 joints: the model has 2", 5000));
  EXPECT_EQ(controller.signalAndWait(SIGINT, 10000), 0);
}
}  // namespace

namespace {
TEST(AppsEndToEnd, ARepeatedStateGetsTheSameAnswerAgain) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto controller = startController(hub.url(), {"--mode", "pd+dg", "--target", "cartesian"});
  auto connection = gravcomp::apps::openLcm(hub.url());
  gravcomp::testing::Recorder recorder;
  connection->subscribe("GRAVCOMP_COMMAND", &gravcomp::testing::Recorder::onMessage, &recorder);
  ASSERT_TRUE(gravcomp::testing::syncWithHub(*connection));
  gravcomp_lcm::lcmt_joint_state state{};
  state.num_joints = 3;
  state.position[0] = 0.6;
  state.position[1] = 1.5;
  state.position[2] = 0.41;
  for (std::int64_t utime : {0, 1000, 1000, 2000}) {  // the second 1 ms state is a repeat
    state.utime = utime;
    connection->publish("GRAVCOMP_JOINT_STATE", &state);
    const std::size_t before = recorder.count("GRAVCOMP_COMMAND");
    ASSERT_TRUE(gravcomp::testing::pumpUntil(*connection, [&] { return recorder.count("GRAVCOMP_COMMAND") > before; }));
  }
  std::vector<gravcomp_lcm::lcmt_torque_command> answers;
  for (const auto& r : recorder.got) {
    gravcomp_lcm::lcmt_torque_command c{};
    ASSERT_GT(c.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
    if (c.state_utime == 1000) answers.push_back(c);
  }
  ASSERT_EQ(answers.size(), 2u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(answers[0].torque[i], answers[1].torque[i]);
  EXPECT_EQ(controller->signalAndWait(SIGINT, 10000), 0);
  const Summary s = parseSummary(controller->readAll(5000));
  EXPECT_EQ(s.ticks, 3) << s.line;  // the repeat was answered, not recomputed
}
}  // namespace

namespace {
// --base and --tip on both apps: the mobile manipulator's arm on its wheeled base (a floating
// odometry joint above it, wheels, head and fingers beside or off the chain), held on a tilted
// base. PD alone sags under the 20 kg torso and arm; PD+DG holds exactly.
Summary mobileManipulatorError(const std::string& mode) {
  const std::string urdf = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/mobile_manipulator.urdf";
  const std::vector<std::string> chain = {"--urdf", urdf, "--base", "base_link", "--tip", "tool_frame"};
  // PD alone lets the arm sag past the torso's lower limit and faster than its speed limits:
  // widen the controller's plausibility bounds so that it keeps answering.
  std::vector<std::string> controller_args = chain;
  controller_args.insert(controller_args.end(), {"--mode", mode, "--settle", "1", "--limit-margin", "10,10", "--max-velocity",
                                                 "100,100,100,100,100,100,100"});
  std::vector<std::string> plant_args = chain;
  plant_args.insert(plant_args.end(), {"--motion", "tilt axis=y deg=15", "--duration", "1.6", "--rotor-inertia",
                                       "0.05,0.05,0.05,0.05,0.05,0.05,0.05"});
  return controlledRun(controller_args, plant_args);
}

TEST(AppsEndToEnd, AChosenBaseWorksAcrossPlantAndController) {
  const Summary dg = mobileManipulatorError("pd+dg");
  const Summary pd = mobileManipulatorError("pd");
  ASSERT_GE(dg.error, 0) << "no summary";
  ASSERT_GE(pd.error, 0) << "no summary";
  EXPECT_LT(dg.error, 1e-6) << dg.line;
  EXPECT_GT(pd.error, 1e-3) << pd.line;
}
}  // namespace

namespace {
// SG alone, no feedback (the thesis's hold-by-hand test): the RAVEN holds still on a level base
// and drifts away on a tilted one. The bounds are widened so that the controller keeps
// answering while the arm falls.
Summary sgAloneError(const std::string& motion) {
  return controlledRun({"--mode", "sg", "--settle", "0.2", "--limit-margin", "100,100", "--max-velocity", "1000,1000,1000"},
                       {"--motion", motion, "--duration", "1.0"});
}

TEST(AppsEndToEnd, SgAloneHoldsALevelBaseAndDriftsOnATiltedOne) {
  const Summary level = sgAloneError("still");
  const Summary tilted = sgAloneError("tilt axis=y deg=20");
  ASSERT_GE(level.error, 0) << "no summary";
  ASSERT_GE(tilted.error, 0) << "no summary";
  EXPECT_LT(level.error, 1e-6) << level.line;
  EXPECT_GT(tilted.error, 1e-2) << tilted.line;
}
}  // namespace

namespace {
// Attacks on the live hub while a real-time plant runs under control: a finite but absurd state,
// a state from the past and one from the far future of the plant's own run, and a replayed run
// interleaved with the live one. None is answered, each is counted, the target never jumps, every
// command stays within the arm's limits, and the plant runs to its end.
TEST(AppsEndToEnd, ForgedStatesOnTheLiveHubAreNeverAnswered) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto controller = startController(hub.url(), {"--mode", "pd+dg", "--target", "joint-sine", "--sine-amp", "0.05,0.05,0.005", "--period", "2"});
  auto connection = gravcomp::apps::openLcm(hub.url());
  lcm::LCM& lcm = *connection;
  gravcomp::testing::Recorder recorder;
  lcm.subscribe("GRAVCOMP_JOINT_STATE", &gravcomp::testing::Recorder::onMessage, &recorder);
  lcm.subscribe("GRAVCOMP_COMMAND", &gravcomp::testing::Recorder::onMessage, &recorder);
  lcm.subscribe("GRAVCOMP_STATUS", &gravcomp::testing::Recorder::onMessage, &recorder);
  ASSERT_TRUE(gravcomp::testing::syncWithHub(lcm));
  Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--duration", "2.5"}, Child::DevNull, Child::Inherit);

  gravcomp_lcm::lcmt_joint_state live{};
  const auto latestLive = [&] {
    for (auto r = recorder.got.rbegin(); r != recorder.got.rend(); ++r)
      if (r->channel == "GRAVCOMP_JOINT_STATE" && live.decode(r->data.data(), 0, static_cast<int>(r->data.size())) > 0) return true;
    return false;
  };
  ASSERT_TRUE(gravcomp::testing::pumpUntil(lcm, latestLive, 10000));
  gravcomp::testing::pumpFor(lcm, 500);
  ASSERT_TRUE(latestLive());
  // The plant stamps whole milliseconds: the forgeries' odd microseconds tell their answers apart.
  gravcomp_lcm::lcmt_joint_state absurd = live, past = live, future = live, replayed = live;
  absurd.utime = live.utime + 1;
  absurd.position[0] = 1e300;
  past.utime = live.utime - 1000000 + 3;
  future.utime = (std::int64_t{1} << 62) + 5;
  lcm.publish("GRAVCOMP_JOINT_STATE", &absurd);
  lcm.publish("GRAVCOMP_JOINT_STATE", &past);
  gravcomp::testing::pumpFor(lcm, 20);
  lcm.publish("GRAVCOMP_JOINT_STATE", &future);
  gravcomp::testing::pumpFor(lcm, 20);
  replayed.run_id = live.run_id ^ 0x5a5a;
  for (int k = 0; k < 5; ++k) {  // a replayed run, one state every 10 ms: the live run comes in between
    replayed.utime = 7000000 + 10000 * k + 7;
    lcm.publish("GRAVCOMP_JOINT_STATE", &replayed);
    gravcomp::testing::pumpFor(lcm, 10);
  }
  while (plant.running()) gravcomp::testing::pumpFor(lcm, 50);
  EXPECT_EQ(plant.wait(20000), 0) << "the plant ran to its end";
  gravcomp::testing::pumpFor(lcm, 200);

  const Eigen::Vector3d limits(24.0, 21.0, 380.0);  // the RAVEN arm's effort limits, the default bounds
  long commands = 0;
  Status last{};
  double largest_target_step = 0;
  bool have_target = false;
  Eigen::Vector3d previous_target;
  for (const auto& r : recorder.got) {
    if (r.channel == "GRAVCOMP_COMMAND") {
      gravcomp_lcm::lcmt_torque_command command{};
      ASSERT_GT(command.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
      ++commands;
      EXPECT_EQ(command.state_utime % 1000, 0) << "a forged state was answered: " << command.state_utime;
      EXPECT_EQ(command.run_id, live.run_id);
      for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(command.torque[i]), limits[i]);
    } else if (r.channel == "GRAVCOMP_STATUS") {
      ASSERT_GT(last.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
      const Eigen::Vector3d target(last.target[0], last.target[1], last.target[2]);
      if (have_target) largest_target_step = std::max(largest_target_step, (target - previous_target).cwiseAbs().maxCoeff());
      previous_target = target;
      have_target = true;
    }
  }
  EXPECT_GT(commands, 1500);
  EXPECT_GE(last.rejected_limits, 1);
  EXPECT_GE(last.rejected_time, 1 + 1 + 4) << "the past state, the future one and the interrupted replay";
  // The sine moves at most 0.05 * 2 pi / 2 s = 0.16 rad/s: a few milliseconds' worth per status.
  EXPECT_LT(largest_target_step, 0.005) << "the target jumped";
  EXPECT_EQ(controller->signalAndWait(SIGINT, 10000), 0);
}
}  // namespace

namespace {
// The plant's side of the same rules: only commands that answer a state it sent are applied, and
// without one it brakes (or, if asked, applies zero torque) — never the last command for ever.
struct PlantWatch {
  std::vector<gravcomp_lcm::lcmt_joint_state> states;
  void collect(const gravcomp::testing::Recorder& recorder) {
    states.clear();
    for (const auto& r : recorder.got) {
      if (r.channel != "GRAVCOMP_JOINT_STATE") continue;
      gravcomp_lcm::lcmt_joint_state s{};
      if (s.decode(r.data.data(), 0, static_cast<int>(r.data.size())) > 0) states.push_back(s);
    }
  }
  // The largest joint movement between the states stamped in [from, to] seconds.
  double movement(double from, double to) const {
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9}, most = 0;
    for (const auto& s : states) {
      if (s.utime * 1e-6 < from || s.utime * 1e-6 > to) continue;
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], s.position[i]);
        hi[i] = std::max(hi[i], s.position[i]);
        most = std::max(most, hi[i] - lo[i]);
      }
    }
    return most;
  }
};

std::string plantRunWithoutController(const std::vector<std::string>& extra, PlantWatch& watch, bool forge_future_command) {
  auto hub = startHub();
  EXPECT_GT(hub.port, 0);
  auto connection = gravcomp::apps::openLcm(hub.url());
  gravcomp::testing::Recorder recorder;
  connection->subscribe("GRAVCOMP_JOINT_STATE", &gravcomp::testing::Recorder::onMessage, &recorder);
  EXPECT_TRUE(gravcomp::testing::syncWithHub(*connection));
  std::vector<std::string> args = {GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--duration", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  Child plant(args, Child::Pipe, Child::Inherit);
  EXPECT_TRUE(gravcomp::testing::pumpUntil(*connection, [&] { return recorder.count("GRAVCOMP_JOINT_STATE") > 50; }, 10000));
  if (forge_future_command) {
    watch.collect(recorder);
    gravcomp_lcm::lcmt_torque_command command{};
    command.num_joints = 3;
    command.run_id = watch.states.back().run_id;
    command.state_utime = std::int64_t{1} << 62;  // "answers" a state from the far future
    command.torque[0] = 20.0;
    command.torque[1] = -20.0;
    command.torque[2] = 300.0;
    connection->publish("GRAVCOMP_COMMAND", &command);
    command.state_utime = watch.states.back().utime + 1;  // a stamp it never sent
    connection->publish("GRAVCOMP_COMMAND", &command);
  }
  while (plant.running()) gravcomp::testing::pumpFor(*connection, 20);
  EXPECT_EQ(plant.wait(1000), 0);
  watch.collect(recorder);
  return plant.readAll(1000);
}

TEST(AppsEndToEnd, WithoutCommandsThePlantBrakesByDefault) {
  PlantWatch braked, falling;
  const std::string out = plantRunWithoutController({}, braked, true);
  EXPECT_NE(out.find("without a command: brake"), std::string::npos) << out;
  EXPECT_NE(out.find("(2 rejected)"), std::string::npos) << "the forged commands were counted: " << out;
  EXPECT_LT(braked.movement(0.0, 1.0), 1e-9) << "the brakes held every joint for the whole run";
  const std::string zero = plantRunWithoutController({"--on-timeout", "zero"}, falling, false);
  EXPECT_NE(zero.find("without a command: zero torque"), std::string::npos) << zero;
  EXPECT_GT(falling.movement(0.0, 1.0), 0.01) << "with zero torque the arm falls";
}

TEST(AppsEndToEnd, AKilledControllerLeavesTheArmBraked) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto controller = startController(hub.url(), {"--mode", "pd+dg"});
  auto connection = gravcomp::apps::openLcm(hub.url());
  gravcomp::testing::Recorder recorder;
  connection->subscribe("GRAVCOMP_JOINT_STATE", &gravcomp::testing::Recorder::onMessage, &recorder);
  connection->subscribe("GRAVCOMP_COMMAND", &gravcomp::testing::Recorder::onMessage, &recorder);
  ASSERT_TRUE(gravcomp::testing::syncWithHub(*connection));
  const double command_timeout = 0.02;  // s of simulated time a command stays valid
  Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--duration", "2", "--motion", "tilt axis=y deg=15", "--command-timeout",
               std::to_string(command_timeout)},
              Child::Pipe, Child::Inherit);
  PlantWatch watch;
  ASSERT_TRUE(gravcomp::testing::pumpUntil(*connection, [&] { return recorder.count("GRAVCOMP_JOINT_STATE") > 700; }, 10000));
  controller->signalAndWait(SIGKILL, 5000);
  while (plant.running()) gravcomp::testing::pumpFor(*connection, 20);
  EXPECT_EQ(plant.wait(1000), 0);
  watch.collect(recorder);
  ASSERT_FALSE(watch.states.empty());
  // The kill, in the plant's time: the state the controller's last command answered (however late a
  // loaded machine delivered the SIGKILL). From one command timeout and a tick after it, the brakes.
  double last_answered = -1;
  for (const auto& r : recorder.got) {
    gravcomp_lcm::lcmt_torque_command c{};
    if (r.channel == "GRAVCOMP_COMMAND" && c.decode(r.data.data(), 0, static_cast<int>(r.data.size())) > 0)
      last_answered = std::max(last_answered, c.state_utime * 1e-6);
  }
  ASSERT_GT(last_answered, 0.3) << "the controller answered states before the kill";
  const double braked_from = last_answered + command_timeout + 0.002;
  ASSERT_LT(braked_from, 1.9) << "the kill came too late to see the brakes";
  EXPECT_LT(watch.movement(braked_from, 2.0), 1e-9) << "braked once the commands stopped, from " << braked_from << " s";
  // Every tick from there to the end of the 2 s run (1 kHz) braked, as the plant counts them too.
  const std::string out = plant.readAll(1000);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"((\d+) braked without a valid command)"))) << out;
  EXPECT_GE(std::stol(m[1]), std::lround((2.0 - braked_from) * 1000)) << out;
}
}  // namespace

namespace {
// --push: an external torque on the shoulder for 0.3 s. The truth channel carries it; the joint
// state's torque stays what the actuators applied (the command answering the previous state).
TEST(AppsEndToEnd, APushShowsInTheTruthAndNeverInTheJointStateTorque) {
  auto hub = startHub();
  ASSERT_GT(hub.port, 0);
  auto connection = gravcomp::apps::openLcm(hub.url());
  gravcomp::testing::Recorder recorder;
  for (const char* channel : {"GRAVCOMP_JOINT_STATE", "GRAVCOMP_TRUTH", "GRAVCOMP_COMMAND"})
    connection->subscribe(channel, &gravcomp::testing::Recorder::onMessage, &recorder);
  ASSERT_TRUE(gravcomp::testing::syncWithHub(*connection));
  auto controller = startController(hub.url(), {"--mode", "pd+dg"});
  Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--lockstep", "--duration", "1.2", "--truth-rate", "1000",
               "--push", "0.5,shoulder,3.0,0.3", "--push", "0.6,2,-1.0,0.1"},
              Child::Pipe, Child::Inherit);
  while (plant.running()) gravcomp::testing::pumpFor(*connection, 20);
  ASSERT_EQ(plant.wait(1000), 0);
  const std::string out = plant.readAll(1000);
  EXPECT_NE(out.find("push on joint 1 (shoulder): 3 N m or N from 0.5 s for 0.3 s"), std::string::npos) << out;
  controller->signalAndWait(SIGINT, 10000);
  std::map<std::int64_t, double> commanded;  // state stamp -> shoulder command
  std::vector<gravcomp_lcm::lcmt_joint_state> states;
  int truths = 0;
  double moved = 0.0, before = 0.0;
  for (const auto& r : recorder.got) {
    if (r.channel == "GRAVCOMP_TRUTH") {
      gravcomp_lcm::lcmt_plant_truth t{};
      ASSERT_GT(t.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
      const double time = t.utime * 1e-6;
      bool near_an_edge = false;  // the tick at an edge may fall either side of it
      for (double edge : {0.5, 0.6, 0.7, 0.8}) near_an_edge = near_an_edge || std::abs(time - edge) < 1.5e-3;
      if (near_an_edge) continue;
      const double shoulder = time > 0.5 && time < 0.8 ? 3.0 : 0.0;
      const double elbow = time > 0.6 && time < 0.7 ? -1.0 : 0.0;
      EXPECT_EQ(t.external_torque[0], shoulder) << time;
      EXPECT_EQ(t.external_torque[1], elbow) << time;
      EXPECT_EQ(t.external_torque[2], 0.0) << time;
      ++truths;
    } else if (r.channel == "GRAVCOMP_COMMAND") {
      gravcomp_lcm::lcmt_torque_command c{};
      ASSERT_GT(c.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
      commanded[c.state_utime] = c.torque[0];
    } else {
      gravcomp_lcm::lcmt_joint_state st{};
      ASSERT_GT(st.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
      states.push_back(st);
    }
  }
  EXPECT_GT(truths, 1000);
  int compared = 0;
  for (std::size_t k = 1; k < states.size(); ++k) {
    const auto answer = commanded.find(states[k - 1].utime);
    if (answer == commanded.end() || states[k].utime != states[k - 1].utime + 1000) continue;
    EXPECT_EQ(states[k].torque[0], answer->second) << states[k].utime;  // the actuators' torque, no push in it
    ++compared;
    const double time = states[k].utime * 1e-6;
    const double step = std::abs(states[k].position[0] - states[k - 1].position[0]);
    (time > 0.5 && time < 0.8 ? moved : before) += time < 0.8 ? step : 0.0;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(moved, 10 * before) << "the push moved the shoulder";
}
}  // namespace

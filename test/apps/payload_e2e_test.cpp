// A tool change as processes over a hub: gravcomp-plant --attach puts 250 g on the RAVEN's tool
// point at t = 2 s on a base tilted 20 degrees (the truth channel says so, the controller is not
// told), and gravcomp-controller --payload-estimation on estimates it while the arm holds: the
// status and the summary end with the payload applied, within 5 % of the truth. Bad tool-change
// and estimation options are one line and exit 2.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp_lcm/lcmt_controller_status.hpp"
#include "gravcomp_lcm/lcmt_plant_truth.hpp"
#include "lcm_common.hpp"
#include "lcm_test_util.hpp"

namespace {
using gravcomp::testing::Child;

TEST(PayloadApps, ThePlantsToolChangeIsEstimatedByTheController) {
  auto hub = gravcomp::testing::startHub();
  ASSERT_GT(hub.port, 0);
  auto connection = gravcomp::apps::openLcm(hub.url());
  gravcomp::testing::Recorder recorder;
  for (const char* channel : {"GRAVCOMP_STATUS", "GRAVCOMP_TRUTH"})
    connection->subscribe(channel, &gravcomp::testing::Recorder::onMessage, &recorder);
  ASSERT_TRUE(gravcomp::testing::syncWithHub(*connection));
  Child controller({GRAVCOMP_CONTROLLER_EXE, "--lcm-url", hub.url(), "--mode", "pd+dg", "--payload-estimation", "on"}, Child::Pipe,
                   Child::DevNull);
  ASSERT_TRUE(controller.readLine(10000));  // subscribed
  Child plant({GRAVCOMP_PLANT_EXE, "--lcm-url", hub.url(), "--lockstep", "--accuracy", "1e-4", "--truth-rate", "100", "--duration", "7",
               "--motion", "tilt axis=y deg=20", "--attach", "2,tool,0.25"},
              Child::Pipe, Child::Inherit);
  while (plant.running()) gravcomp::testing::pumpFor(*connection, 20);
  EXPECT_EQ(plant.wait(1000), 0);
  controller.signalAndWait(SIGINT, 10000);
  const std::string summary = controller.readAll(1000);
  EXPECT_NE(summary.find("payload_state=applied payload_mass=0.2"), std::string::npos) << summary;

  int truths_before = 0, truths_after = 0;
  gravcomp_lcm::lcmt_controller_status last{};
  for (const auto& r : recorder.got) {
    if (r.channel == "GRAVCOMP_TRUTH") {
      gravcomp_lcm::lcmt_plant_truth t{};
      ASSERT_GT(t.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
      if (t.utime < 1990000) {
        EXPECT_EQ(t.num_attached, 0) << t.utime;
        ++truths_before;
      } else if (t.utime > 2010000) {
        ASSERT_EQ(t.num_attached, 1) << t.utime;
        EXPECT_EQ(t.attached_mass[0], 0.25);
        EXPECT_EQ(t.attached_joint[0], 2);
        ++truths_after;
      }
    } else {
      ASSERT_GT(last.decode(r.data.data(), 0, static_cast<int>(r.data.size())), 0);
    }
  }
  EXPECT_GT(truths_before, 100);
  EXPECT_GT(truths_after, 300);
  EXPECT_EQ(last.payload_state, gravcomp_lcm::lcmt_controller_status::PAYLOAD_APPLIED);
  EXPECT_NEAR(last.payload_mass, 0.25, 0.05 * 0.25);
  EXPECT_GT(last.payload_sigma[0], 0.0);
  EXPECT_LT(last.payload_sigma[0], 0.02);
}

TEST(PayloadApps, BadToolChangesAndEstimationOptionsAreOneLine) {
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const std::vector<Case> cases = {
      {{GRAVCOMP_PLANT_EXE, "--attach", "1,nowhere,1"}, "no link 'nowhere'"},
      {{GRAVCOMP_PLANT_EXE, "--attach", "1,tool,-1"}, "mass"},
      {{GRAVCOMP_PLANT_EXE, "--attach", "1,tool"}, "T,WHERE,KG"},
      {{GRAVCOMP_PLANT_EXE, "--attach", "nan,tool,1"}, "attach"},
      {{GRAVCOMP_PLANT_EXE, "--attach", "1,tool,1,0,0,50"}, "centre of mass"},
      {{GRAVCOMP_PLANT_EXE, "--detach", "1,tool"}, "nothing is attached"},
      {{GRAVCOMP_PLANT_EXE, "--attach", "2,tool,1", "--detach", "1,tool"}, "nothing is attached"},
      {{GRAVCOMP_CONTROLLER_EXE, "--payload-estimation", "maybe"}, "off, on or verify"},
      {{GRAVCOMP_CONTROLLER_EXE, "--payload-max", "2"}, "needs --payload-estimation"},
      {{GRAVCOMP_CONTROLLER_EXE, "--payload-estimation", "on", "--payload-radius", "-1"}, "payload-radius"},
      {{GRAVCOMP_CONTROLLER_EXE, "--payload-estimation", "on", "--mode", "dg"}, "PD term"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.begin() + 1, {"--lcm-url", "tcpq://127.0.0.1:9"});  // nothing listens: a run would fail later
    Child tool(args, Child::DevNull, Child::Pipe);
    EXPECT_EQ(tool.wait(20000), 2) << c.args[1] << " " << c.args[2];
    std::string err;
    int lines = 0;
    for (auto line = tool.readErrLine(1000); line; line = tool.readErrLine(200), ++lines) err += *line + "\n";
    EXPECT_EQ(lines, 1) << err;
    EXPECT_NE(err.find(c.says), std::string::npos) << err;
  }
}

}  // namespace

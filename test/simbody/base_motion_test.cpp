// Base motion specs: what each named motion prescribes, composition, scenario files, bad specs.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "gravcomp/simbody/base_motion.hpp"

namespace {
using gravcomp::simbody::BaseTrajectory;
using gravcomp::simbody::MotionError;
using gravcomp::simbody::parseMotion;

constexpr double kDeg = M_PI / 180.0;

std::string errorOf(const std::string& spec) {
  try {
    parseMotion(spec);
  } catch (const MotionError& e) {
    return e.what();
  }
  return "";
}

TEST(BaseTrajectory, RockSwingsBetweenItsLimits) {
  const BaseTrajectory m = parseMotion("rock axis=y min=10 max=20 freq=1");
  ASSERT_EQ(m.rotations.size(), 1u);
  EXPECT_TRUE(m.rotations[0].axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(m.rotations[0].angle.value(0.0), 15 * kDeg, 1e-15);
  EXPECT_NEAR(m.rotations[0].angle.value(0.25), 20 * kDeg, 1e-12);
  EXPECT_NEAR(m.rotations[0].angle.value(0.75), 10 * kDeg, 1e-12);
  EXPECT_TRUE(m.rotates());
  EXPECT_TRUE(m.turns());
}

TEST(BaseTrajectory, BothSyntaxesAgree) {
  const BaseTrajectory a = parseMotion("rock:axis=x,min=5,max=9,freq=0.5");
  const BaseTrajectory b = parseMotion("rock axis=[1,0,0] min=5 max=9 freq=0.5");
  for (double t : {0.1, 0.7}) EXPECT_DOUBLE_EQ(a.rotations[0].angle.value(t), b.rotations[0].angle.value(t));
}

TEST(BaseTrajectory, TiltIsStaticAndTranslationsDoNotRotate) {
  const BaseTrajectory tilt = parseMotion("tilt axis=[1,1,0] deg=20 pivot=[0,0,0.5]");
  EXPECT_TRUE(tilt.rotates());
  EXPECT_FALSE(tilt.turns());
  EXPECT_NEAR(tilt.rotations[0].axis.norm(), 1.0, 1e-15);
  EXPECT_TRUE(tilt.rotations[0].pivot.isApprox(Eigen::Vector3d(0, 0, 0.5)));
  for (const char* spec : {"still", "accel a=[1,2,3]", "vehicle", "elevator", "heave", "parabolic"}) {
    const BaseTrajectory m = parseMotion(spec);
    EXPECT_FALSE(m.rotates()) << spec;
    EXPECT_FALSE(m.turns()) << spec;
  }
}

TEST(BaseTrajectory, TiltStepsHoldEachTiltThenMoveSmoothly) {
  const BaseTrajectory m = parseMotion("tilt-steps roll=[0,10,-5] pitch=[5,5,20] hold=4 move=2");
  ASSERT_EQ(m.rotations.size(), 2u);
  EXPECT_TRUE(m.rotations[0].axis.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(m.rotations[1].axis.isApprox(Eigen::Vector3d::UnitY()));
  const double roll[] = {0, 10, -5}, pitch[] = {5, 5, 20};
  for (int k = 0; k < 3; ++k)
    for (double into : {0.0, 2.0, 3.999}) {
      const double t = 6.0 * k + into;  // each step: 4 s held, then 2 s moving
      EXPECT_NEAR(m.rotations[0].angle.value(t), roll[k] * kDeg, 1e-12) << t;
      EXPECT_NEAR(m.rotations[1].angle.value(t), pitch[k] * kDeg, 1e-12) << t;
      EXPECT_NEAR(m.rotations[0].angle.rate(t), 0.0, 1e-12) << t;
    }
  EXPECT_NEAR(m.rotations[0].angle.value(5.0), 5 * kDeg, 1e-12);  // half way through the move
  EXPECT_GT(m.rotations[0].angle.rate(5.0), 0.0);
  EXPECT_NEAR(m.rotations[0].angle.value(100.0), -5 * kDeg, 1e-12);  // stays at the last
  EXPECT_TRUE(m.turns());
  EXPECT_NE(errorOf("tilt-steps roll=[0,10] pitch=[0]"), "");
  EXPECT_NE(errorOf("tilt-steps roll=[95] pitch=[0]"), "");
  EXPECT_NE(errorOf("tilt-steps hold=0"), "");
}

TEST(BaseTrajectory, VehicleComesToRest) {
  const BaseTrajectory m = parseMotion("vehicle axis=x accel=2 accel_time=3 cruise=1 brake=4");
  EXPECT_NEAR(m.translation[0].acceleration(1.0), 2.0, 0.0);
  EXPECT_NEAR(m.translation[0].rate(3.5), 6.0, 1e-12);
  EXPECT_NEAR(m.translation[0].acceleration(4.5), -4.0, 0.0);
  EXPECT_NEAR(m.translation[0].rate(10.0), 0.0, 1e-12);  // braked for 1.5 s to rest
  EXPECT_EQ(m.translation[1].value(2.0), 0.0);
}

TEST(BaseTrajectory, ParabolicFlightSpansItsSpecificForce) {
  const BaseTrajectory m = parseMotion("parabolic high=1.8 low=0 pull=20 float=20");
  // specific force along z = vertical acceleration + 9.81
  EXPECT_NEAR(m.translation[2].acceleration(10.0) + 9.81, 1.8 * 9.81, 1e-12);
  EXPECT_NEAR(m.translation[2].acceleration(30.0) + 9.81, 0.0, 1e-12);
  EXPECT_NEAR(m.translation[2].acceleration(50.0) + 9.81, 1.8 * 9.81, 1e-12);
  EXPECT_NEAR(m.translation[2].acceleration(70.0), 0.0, 0.0);
}

TEST(BaseTrajectory, ShipAndHeaveSumTheirSinusoids) {
  const BaseTrajectory heave = parseMotion("heave amp=[0.5,0.2] freq=[0.1,0.3]");
  const double t = 1.3;
  EXPECT_NEAR(heave.translation[2].value(t), 0.5 * std::sin(2 * M_PI * 0.1 * t) + 0.2 * std::sin(2 * M_PI * 0.3 * t), 1e-15);
  const BaseTrajectory ship = parseMotion("ship roll=[5,1] roll_freq=[0.1,0.4] pitch=[2] pitch_freq=[0.15]");
  EXPECT_EQ(ship.rotations.size(), 2u);
  EXPECT_TRUE(ship.turns());
}

TEST(BaseTrajectory, TurnYawsAboutAVerticalAxisOffsetByTheRadius) {
  const BaseTrajectory m = parseMotion("turn rate=0.4 radius=7");
  ASSERT_EQ(m.rotations.size(), 1u);
  EXPECT_TRUE(m.rotations[0].axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(m.rotations[0].pivot.isApprox(Eigen::Vector3d(0, 7, 0)));
  EXPECT_NEAR(m.rotations[0].angle.rate(3.0), 0.4, 1e-15);
}

TEST(BaseTrajectory, CompositionAddsTranslationsAndChainsRotations) {
  const BaseTrajectory m = gravcomp::simbody::parseMotions({"accel a=[1,0,0]", "accel a=[0.5,0,2]", "tilt axis=x deg=5", "rock axis=y"});
  EXPECT_NEAR(m.translation[0].acceleration(1.0), 1.5, 1e-15);
  EXPECT_NEAR(m.translation[2].acceleration(1.0), 2.0, 1e-15);
  EXPECT_EQ(m.rotations.size(), 2u);
  EXPECT_NE(m.description.find(" + "), std::string::npos);
}

TEST(BaseTrajectory, ScenarioFileSkipsCommentsAndCombines) {
  const std::string path = ::testing::TempDir() + "/scenario.txt";
  std::ofstream(path) << "# a ship in a turn\n\nship\n  turn rate=0.1 radius=50\n";
  const BaseTrajectory m = gravcomp::simbody::loadScenario(path);
  EXPECT_EQ(m.rotations.size(), 3u);
  EXPECT_THROW(gravcomp::simbody::loadScenario(path + ".missing"), MotionError);
  const std::string empty = ::testing::TempDir() + "/empty_scenario.txt";
  std::ofstream(empty) << "# nothing\n";
  EXPECT_THROW(gravcomp::simbody::loadScenario(empty), MotionError);
  const std::string bad = ::testing::TempDir() + "/bad_scenario.txt";
  std::ofstream(bad) << "tilt deg=5\nwobble\n";
  try {
    gravcomp::simbody::loadScenario(bad);
    FAIL() << "a scenario with an unknown motion loaded";
  } catch (const MotionError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_scenario.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wobble"), std::string::npos) << e.what();
  }
}

TEST(BaseTrajectory, BadSpecsSayWhatIsWrong) {
  EXPECT_NE(errorOf("wobble").find("unknown motion 'wobble'"), std::string::npos);
  EXPECT_NE(errorOf("wobble").find("rock"), std::string::npos);  // lists the known ones
  EXPECT_NE(errorOf("tilt degrees=20").find("unknown parameter 'degrees'"), std::string::npos);
  EXPECT_NE(errorOf("rock freq=-1").find("freq"), std::string::npos);
  EXPECT_NE(errorOf("rock min=20 max=10").find("max"), std::string::npos);
  EXPECT_NE(errorOf("tilt axis=[0,0,0]").find("zero axis"), std::string::npos);
  EXPECT_NE(errorOf("tilt deg=nan").find("not a finite number"), std::string::npos);
  EXPECT_NE(errorOf("tilt deg=abc").find("not a finite number"), std::string::npos);
  EXPECT_NE(errorOf("tilt pivot=[1,2]").find("3 are expected"), std::string::npos);
  EXPECT_NE(errorOf("tilt pivot=[1,2,3").find("unbalanced"), std::string::npos);
  EXPECT_NE(errorOf("tilt deg=1 deg=2").find("twice"), std::string::npos);
  EXPECT_NE(errorOf("tilt 20").find("key=value"), std::string::npos);
  EXPECT_NE(errorOf("heave amp=[1,2] freq=[1]").find("frequencies"), std::string::npos);
  EXPECT_NE(errorOf("vehicle brake=0").find("positive"), std::string::npos);
  EXPECT_NE(errorOf("parabolic low=2 high=1").find("low"), std::string::npos);
  EXPECT_FALSE(errorOf("").empty());
}
}  // namespace

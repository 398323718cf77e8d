// perturbInertials: a model error drawn from a seed into a URDF, within its bounds, the same for the
// same seed, with a payload that adds exactly its mass at the tool point.
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/urdf.hpp"
#include "gravcomp/urdf_model_error.hpp"

namespace {

std::string ravenLeft() {
  std::ifstream in(GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(ModelError, StaysWithinItsBoundsAndRepeatsForItsSeed) {
  const std::string xml = ravenLeft();
  const gravcomp::ChainSpec nominal = gravcomp::specFromUrdfString(xml);
  for (unsigned seed : {1u, 2u, 99u}) {
    gravcomp::InertialPerturbation e;
    e.seed = seed;
    const auto perturbed = gravcomp::perturbInertials(xml, {}, e, "raven");
    EXPECT_EQ(perturbed.xml, gravcomp::perturbInertials(xml, {}, e, "raven").xml);
    EXPECT_EQ(perturbed.description.size(), nominal.joints.size());
    const gravcomp::ChainSpec spec = gravcomp::specFromUrdfString(perturbed.xml);
    double changed = 0;
    for (std::size_t j = 0; j < spec.joints.size(); ++j) {
      const double factor = spec.joints[j].link.mass / nominal.joints[j].link.mass;
      EXPECT_GE(factor, 0.9 - 1e-9);
      EXPECT_LE(factor, 1.1 + 1e-9);
      const Eigen::Vector3d shift = spec.joints[j].link.com - nominal.joints[j].link.com;
      EXPECT_LE(shift.cwiseAbs().maxCoeff(), 0.005 + 1e-9);
      changed += std::abs(factor - 1) + shift.norm();
    }
    EXPECT_GT(changed, 1e-3) << "something moved";
  }
  gravcomp::InertialPerturbation a, b;
  b.seed = 2;
  EXPECT_NE(gravcomp::perturbInertials(xml, {}, a, "raven").xml, gravcomp::perturbInertials(xml, {}, b, "raven").xml);
}

TEST(ModelError, APayloadAddsItsMassAtTheToolPoint) {
  const std::string xml = ravenLeft();
  gravcomp::InertialPerturbation e;
  e.mass_spread = 0.0;
  e.com_offset = 0.0;
  e.payload = 0.2;
  const gravcomp::ChainSpec nominal = gravcomp::specFromUrdfString(xml);
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfString(gravcomp::perturbInertials(xml, {}, e, "raven").xml);
  const auto& before = nominal.joints.back().link;
  const auto& after = spec.joints.back().link;
  EXPECT_NEAR(after.mass, before.mass + 0.2, 1e-12);
  const Eigen::Vector3d moment = before.mass * before.com + 0.2 * nominal.tool_point;
  EXPECT_LT((after.mass * after.com - moment).norm(), 1e-9);
  for (std::size_t j = 0; j + 1 < spec.joints.size(); ++j) EXPECT_DOUBLE_EQ(spec.joints[j].link.mass, nominal.joints[j].link.mass);
}

TEST(ModelError, RefusesBoundsThatAreNotPhysical) {
  const std::string xml = ravenLeft();
  for (double spread : {-0.1, 1.0, double(NAN)}) {
    gravcomp::InertialPerturbation e;
    e.mass_spread = spread;
    EXPECT_THROW(gravcomp::perturbInertials(xml, {}, e, "raven"), gravcomp::ModelError) << spread;
  }
  gravcomp::InertialPerturbation e;
  e.payload = -1;
  EXPECT_THROW(gravcomp::perturbInertials(xml, {}, e, "raven"), gravcomp::ModelError);
  EXPECT_THROW(gravcomp::perturbInertials("<robot", {}, {}, "broken"), gravcomp::UrdfError);
}

}  // namespace

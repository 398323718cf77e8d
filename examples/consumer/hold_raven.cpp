// The torques that hold the RAVEN II left arm at home on a base tilted 20 degrees about x,
// from an accelerometer reading — and a 4-link chain, a link count the library does not
// precompile, to show the templates build from the headers.
#include <cmath>
#include <cstdio>

#include <gravcomp/gravcomp.hpp>

int main() {
  const auto arm = gravcomp::raven::chain(gravcomp::raven::Arm::Left);
  gravcomp::Workspace<double, 3> workspace(arm);

  // A sensor aligned with the base reads the specific force: +9.81 "up" in the tilted base.
  const double tilt = 20.0 * M_PI / 180.0;
  const Eigen::Vector3d specific_force(0.0, 9.81 * std::sin(tilt), 9.81 * std::cos(tilt));
  const Eigen::Vector3d gravity = gravcomp::apparentGravity<double>(specific_force, Eigen::Matrix3d::Identity());

  Eigen::Vector3d tau;
  if (gravcomp::compensation(arm, workspace, gravcomp::raven::home(), gravity, tau) != gravcomp::Status::Ok) return 1;
  std::printf("raven-left home, 20 deg tilt: %.6f %.6f %.6f\n", tau[0], tau[1], tau[2]);

  gravcomp::ChainSpec spec;
  for (int i = 0; i < 4; ++i) {
    gravcomp::JointSpec joint;
    joint.name = "j" + std::to_string(i);
    joint.position = Eigen::Vector3d(0.3, 0.0, 0.0);
    joint.axis = Eigen::Vector3d::UnitY();
    joint.link.mass = 1.0;
    joint.link.com = Eigen::Vector3d(0.15, 0.0, 0.0);
    spec.joints.push_back(joint);
  }
  const gravcomp::Chain<float, 4> chain(spec);
  const Eigen::Vector4f tau4 = gravcomp::compensation(chain, Eigen::Vector4f::Zero(), gravcomp::levelGravity<float>());
  std::printf("4-link float chain, straight out: %.4f %.4f %.4f %.4f\n", tau4[0], tau4[1], tau4[2], tau4[3]);
  return 0;
}

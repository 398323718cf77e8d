// Checks libgravcomp on your URDF against Simbody on a base tilted 20 degrees: the largest
// difference between gravcomp's compensation and Simbody's hold torque over a few poses.
#include <cstdio>
#include <iostream>

#include <gravcomp/gravcomp.hpp>
#include <gravcomp/simbody/harness.hpp>
#include <gravcomp/urdf.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_on_simbody FILE.urdf\n";
    return 2;
  }
  try {
    const auto chain = gravcomp::loadUrdf<double, gravcomp::Dynamic>(argv[1]);
    gravcomp::simbody::SimbodyArm truth(argv[1], gravcomp::simbody::parseMotion("tilt axis=x deg=20"));
    gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
    Eigen::VectorXd tau(chain.size());
    double worst = 0.0;
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd q = Eigen::VectorXd::Constant(chain.size(), 0.1 * k)
                                    .cwiseMax(chain.lowerLimits()).cwiseMin(chain.upperLimits());
      const auto reading = truth.sensor(0.0, gravcomp::simbody::SensorMount{});
      if (gravcomp::compensation(chain, workspace, q, Eigen::Vector3d(-reading.specific_force), tau) != gravcomp::Status::Ok)
        return 1;
      worst = std::max(worst, (tau - truth.holdTorque(0.0, q)).cwiseAbs().maxCoeff());
    }
    std::printf("largest difference from Simbody: %.3g\n", worst);
    return worst < 1e-9 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

// Compensation torques of any URDF arm at q = 0 under level gravity.
#include <cstdio>
#include <iostream>

#include <gravcomp/gravcomp.hpp>
#include <gravcomp/urdf.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: hold_urdf FILE.urdf\n";
    return 2;
  }
  try {
    const auto chain = gravcomp::loadUrdf<double, gravcomp::Dynamic>(argv[1]);
    gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
    Eigen::VectorXd tau(chain.size());
    const gravcomp::Status status =
        gravcomp::compensation(chain, workspace, Eigen::VectorXd::Zero(chain.size()), gravcomp::levelGravity(), tau);
    if (status != gravcomp::Status::Ok) {
      std::cerr << "cannot compute: " << gravcomp::toString(status) << "\n";
      return 1;
    }
    for (int i = 0; i < chain.size(); ++i) std::printf("%s %.6f\n", chain.jointNames()[i].c_str(), tau[i]);
  } catch (const gravcomp::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}

// Online calibration with gravcomp::identification alone (Eigen, nothing else): a RAVEN II left arm
// carries a tool its model does not know; holds on a base tilted in turn about x and y feed a
// MassIdentifier one by one, as a controller would after a tool change, and the identified model
// then predicts a hold it never saw.
#include <cmath>
#include <cstdio>

#include <gravcomp/gravcomp.hpp>
#include <gravcomp/identification.hpp>

int main() {
  using Chain = gravcomp::Chain<double, 3>;
  const Chain model(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  Chain robot = model;  // the truth: a 60 g tool 0.47 m down the insertion axis
  if (robot.setPayload(2, 0.06, Eigen::Vector3d(0, 0, -0.47)) != gravcomp::Status::Ok) return 1;

  gravcomp::identification::MassIdentifier<3> identifier(model);
  const Eigen::Vector3d home = gravcomp::raven::home();
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d q = home + Eigen::Vector3d(0.5 * std::sin(0.7 * k), 0.4 * std::cos(1.3 * k), 0.08 * std::sin(2.1 * k));
    const double tilt = 0.3 * std::sin(0.37 * k);
    const Eigen::Vector3d axis = k % 2 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d g = Eigen::AngleAxisd(tilt, axis) * Eigen::Vector3d(0, 0, -gravcomp::kStandardGravity);
    if (identifier.addHold(q, g, gravcomp::compensation(robot, q, g)) != gravcomp::Status::Ok) return 1;
  }
  const gravcomp::identification::Result result = identifier.solve();

  const Eigen::Vector3d q(0.6, 1.7, 0.45), g(1.0, -2.0, -9.5);
  gravcomp::Workspace<double, 3> ws(model);
  gravcomp::RegressorMatrix<double, 3> y;
  if (gravcomp::gravityRegressor(model, ws, q, g, y) != gravcomp::Status::Ok) return 1;
  const Eigen::Vector3d predicted = y * result.theta.head(12);
  const Eigen::Vector3d truth = gravcomp::compensation(robot, q, g), before = gravcomp::compensation(model, q, g);
  std::printf("%d holds (%d tilted), rank %d of %d\n", result.holds, result.tilted_holds, result.rank, result.parameter_count);
  std::printf("unseen hold: error %.3g N m identified, %.3g N m nominal\n", (predicted - truth).cwiseAbs().maxCoeff(),
              (before - truth).cwiseAbs().maxCoeff());
  return (predicted - truth).cwiseAbs().maxCoeff() < 1e-9 ? 0 : 1;
}

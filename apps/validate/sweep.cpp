#include "sweep.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "gravcomp/compensation.hpp"
#include "gravcomp/rotating_base.hpp"
#include "gravcomp/sensor.hpp"

namespace gravcomp::validation {

void Errors::add(const Errors& o) {
  sg = std::max(sg, o.sg);
  dg = std::max(dg, o.dg);
  exact = std::max(exact, o.exact);
  sg_share = std::max(sg_share, o.sg_share);
  dg_share = std::max(dg_share, o.dg_share);
  exact_share = std::max(exact_share, o.exact_share);
  hold = std::max(hold, o.hold);
}

std::vector<Eigen::VectorXd> randomPoses(const Chain<double, Dynamic>& chain, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::VectorXd> poses;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(chain.size());
    for (int i = 0; i < chain.size(); ++i) {
      const double span = chain.jointType(i) == JointType::Revolute ? M_PI : 0.5;
      const double lo = std::isfinite(chain.lowerLimits()[i]) ? chain.lowerLimits()[i] : -span;
      const double hi = std::isfinite(chain.upperLimits()[i]) ? chain.upperLimits()[i] : span;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    poses.push_back(q);
  }
  return poses;
}

Errors compare(const Chain<double, Dynamic>& chain, simbody::SimbodyArm& truth, const Sweep& sweep) {
  Workspace<double, Dynamic> workspace(chain);
  Eigen::VectorXd sg(chain.size()), dg(chain.size()), exact(chain.size());
  Errors errors;
  for (double t : sweep.times) {
    const simbody::SensorReading reading = truth.sensor(t, sweep.sensor);
    const Matrix3<double>& r = sweep.sensor.rotation;
    BaseSensorReadings<double> base;
    base.specific_force = r * reading.specific_force;
    base.sensor_position = sweep.sensor.position;
    base.angular_velocity = r * reading.angular_velocity;
    base.angular_acceleration = r * reading.angular_acceleration;
    const Eigen::Vector3d dg_gravity = apparentGravity<double>(reading.specific_force, r);
    for (const Eigen::VectorXd& q : sweep.poses) {
      const Eigen::VectorXd hold = truth.holdTorque(t, q);
      const Status statuses[] = {compensation(chain, workspace, q, levelGravity(sweep.level_gravity), sg),
                                 compensation(chain, workspace, q, dg_gravity, dg),
                                 exactCompensation(chain, workspace, q, base, exact)};
      for (const Status status : statuses)
        if (status != Status::Ok) throw std::runtime_error(std::string("cannot compute the torques: ") + toString(status));
      const double scale = std::max(1.0, hold.cwiseAbs().maxCoeff());
      Errors one;
      one.sg = (sg - hold).cwiseAbs().maxCoeff();
      one.dg = (dg - hold).cwiseAbs().maxCoeff();
      one.exact = (exact - hold).cwiseAbs().maxCoeff();
      one.sg_share = one.sg / scale;
      one.dg_share = one.dg / scale;
      one.exact_share = one.exact / scale;
      one.hold = hold.cwiseAbs().maxCoeff();
      errors.add(one);
    }
  }
  return errors;
}

}  // namespace gravcomp::validation

#pragma once
// A simulated robot and a controller in one process, tick for tick: what gravcomp-plant and
// gravcomp-controller do over LCM in lockstep, without the network, so that experiments run as
// fast as Simbody integrates. Each tick: the pushes active now, the sensor readings due (noise
// added, clipped to the sensor's range) offered to the controller, the joint state ticked, and the
// answer applied for one step (zero torque when the controller gives none).

#include <random>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/control/controller.hpp"
#include "gravcomp/simbody/plant.hpp"

namespace gravcomp::simbody {

/// The accelerometer and gyro a robot reads, as gravcomp-plant models them.
struct SensorModel {
  SensorMount mount;
  double accel_rate = 100.0;                    ///< Hz
  double accel_noise = 0.0;                     ///< m/s^2, standard deviation per axis
  double accel_range = 2.0 * kStandardGravity;  ///< m/s^2 per axis: readings clip there
  double gyro_noise = 0.0;                      ///< rad/s
  unsigned seed = 1;
};

/// Noise and clipping of ideal readings, the same sequence for the same seed (with the same
/// standard library: std::normal_distribution differs between implementations).
class SensorSampler {
 public:
  explicit SensorSampler(const SensorModel& model);
  SensorReading sample(const SensorReading& ideal);
  const SensorModel& model() const { return model_; }

 private:
  SensorModel model_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

struct ClosedLoopOptions {
  double rate = 1000.0;  ///< Hz: joint states, controller ticks and plant steps
  SensorModel sensors;
  std::vector<JointPush> pushes;
  std::int64_t run_id = 1;
};

class ClosedLoop {
 public:
  /// Both must outlive the loop; the plant is reset() by the caller. Throws HarnessError for a
  /// bad rate or a controller for another joint count.
  ClosedLoop(SimbodyPlant& plant, control::Controller& controller, const ClosedLoopOptions& options);
  /// One tick; what the controller made of the state.
  control::TickVerdict step();
  double time() const { return plant_.time(); }
  long ticks() const { return ticks_; }
  long unanswered() const { return unanswered_; }
  /// The last readings offered (noisy, in the sensor frame).
  const SensorReading& lastReading() const { return reading_; }

 private:
  SimbodyPlant& plant_;
  control::Controller& controller_;
  ClosedLoopOptions options_;
  SensorSampler sampler_;
  long accel_every_ = 1, ticks_ = 0, unanswered_ = 0;
  SensorReading reading_{};
  Eigen::VectorXd external_, command_;
};

}  // namespace gravcomp::simbody

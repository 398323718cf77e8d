// actuatorEnvelope(): the closed-form worst case over base motions, a batch sweep over the joint
// ranges, and a pattern search from the sweep's best points (docs/design.md §11).
#include "gravcomp/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gravcomp/batch.hpp"
#include "gravcomp/compensation.hpp"

namespace gravcomp {
namespace {

// The vertical component w of the apparent gravity (world frame) ranges over [low, high].
struct VerticalRange {
  double low, high;
};
VerticalRange verticalRange(const BaseMotionLimits& b) { return {-b.gravity_magnitude - b.vertical_max, -b.gravity_magnitude - b.vertical_min}; }

// With u the world's up direction seen in B (within tilt_max of B's z), g_B = w u + h, h ⊥ u,
// |h| <= horizontal_max. So max a.g = max over c = a.u of F(c) = max(w_low c, w_high c) +
// horizontal_max sqrt(|a|^2 - c^2), c in the interval the cone allows. F is concave on c <= 0 and
// on c >= 0: the best c is an end of the interval, 0, or a stationary point of either piece.
struct BestLean {
  double value, c;
};
BestLean bestLean(const Eigen::Vector3d& a, const BaseMotionLimits& b) {
  const double length = a.norm();
  const VerticalRange w = verticalRange(b);
  const double h = b.horizontal_max;
  if (!(length > 0.0)) return {0.0, 0.0};
  const double cos_tilt = std::cos(b.tilt_max), sin_tilt = std::sin(b.tilt_max);
  const double cos_a = a.z() / length, sin_a = std::hypot(a.x(), a.y()) / length;  // a's angle from z
  const double c_high = cos_a > cos_tilt ? length : length * (cos_a * cos_tilt + sin_a * sin_tilt);
  const double c_low = cos_a < -cos_tilt ? -length : length * (cos_a * cos_tilt - sin_a * sin_tilt);
  const auto f = [&](double c) {
    return (c >= 0.0 ? w.high * c : w.low * c) + h * std::sqrt(std::max(0.0, length * length - c * c));
  };
  BestLean best{f(c_low), c_low};
  const auto consider = [&](double c) {
    c = std::clamp(c, c_low, c_high);
    const double value = f(c);
    if (value > best.value) best = {value, c};
  };
  consider(c_high);
  consider(0.0);
  for (double slope : {w.high, w.low}) {
    const double stationary = h > 0.0 ? slope * length / std::hypot(slope, h) : (slope >= 0.0 ? length : -length);
    // Only on its own piece: the w_high piece is c >= 0, the w_low piece c <= 0.
    if (slope == w.high) consider(std::max(stationary, 0.0));
    if (slope == w.low) consider(std::min(stationary, 0.0));
  }
  return best;
}

WorstBaseState stateFor(const Eigen::Vector3d& a, const BaseMotionLimits& b, double c) {
  WorstBaseState s;
  const VerticalRange w = verticalRange(b);
  const double length = a.norm();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d u = z;
  if (length > 0.0) {
    const double alpha = std::atan2(std::hypot(a.x(), a.y()), a.z());
    const double beta = std::acos(std::clamp(c / length, -1.0, 1.0));
    const double psi = std::clamp(alpha - beta, -b.tilt_max, b.tilt_max);
    const double xy = std::hypot(a.x(), a.y());
    const Eigen::Vector3d e = xy > 1e-300 ? Eigen::Vector3d(a.x() / xy, a.y() / xy, 0.0) : Eigen::Vector3d::UnitX();
    u = std::cos(psi) * z + std::sin(psi) * e;
  }
  const double along = a.dot(u);
  const double vertical_component = along >= 0.0 ? w.high : w.low;
  const Eigen::Vector3d across = a - along * u;
  const Eigen::Vector3d lateral = across.norm() > 1e-12 * std::max(length, 1e-300) ? Eigen::Vector3d(b.horizontal_max * across.normalized())
                                                                                     : Eigen::Vector3d::Zero();
  s.g_B = vertical_component * u + lateral;
  s.value = a.dot(s.g_B);
  s.tilt = std::acos(std::clamp(u.z(), -1.0, 1.0));
  const Eigen::Vector3d axis = u.cross(z);
  s.tilt_axis_B = axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitX();
  s.vertical = -b.gravity_magnitude - vertical_component;
  s.horizontal_acceleration_B = -lateral;
  return s;
}

// The first n primes, Halton's bases.
std::vector<int> primes(int n) {
  std::vector<int> out;
  for (int candidate = 2; static_cast<int>(out.size()) < n; ++candidate) {
    bool prime = true;
    for (int p : out) {
      if (p * p > candidate) break;
      if (candidate % p == 0) prime = false;
    }
    if (prime) out.push_back(candidate);
  }
  return out;
}

double radicalInverse(long k, int base) {
  double result = 0.0, scale = 1.0 / base;
  for (; k > 0; k /= base, scale /= base) result += static_cast<double>(k % base) * scale;
  return result;
}

// The torque vectors a_o(q) (3 x outputs) of the chain and of 1 kg of payload.
class Evaluator {
 public:
  Evaluator(const Chain<double, Dynamic>& chain, const EnvelopeOptions& options, const Eigen::MatrixXd& map)
      : chain_(chain), loaded_(chain), ws_(chain), map_(map), payload_(options.payload_link >= 0 && options.payload_mass_max > 0.0),
        mass_max_(payload_ ? options.payload_mass_max : 0.0) {
    if (payload_) {
      // setPayload replaces a payload: one already there would be lost, so refuse it.
      if (chain.payloadMass(options.payload_link) > 0.0)
        throw ArgumentError("the payload link already carries a payload; clear it first");
      if (loaded_.setPayload(options.payload_link, 1.0, options.payload_com) != Status::Ok)
        throw ArgumentError("the payload's position must be finite");
    }
  }
  bool payload() const { return payload_; }
  double massMax() const { return mass_max_; }
  const Eigen::MatrixXd& map() const { return map_; }
  const Chain<double, Dynamic>& chain() const { return chain_; }
  const Chain<double, Dynamic>& loaded() const { return loaded_; }

  // a (3 x outputs) for the arm, and per kg of payload.
  void vectors(const Eigen::VectorXd& q, Eigen::Matrix3Xd& arm, Eigen::Matrix3Xd& per_kg) {
    const int n = chain_.size();
    Eigen::MatrixXd joint(3, n), joint_loaded(3, n);
    Eigen::VectorXd tau(n);
    for (int axis = 0; axis < 3; ++axis) {
      (void)compensation(chain_, ws_, q, Eigen::Vector3d::Unit(axis), tau);
      joint.row(axis) = tau.transpose();
      if (payload_) {
        (void)compensation(loaded_, ws_, q, Eigen::Vector3d::Unit(axis), tau);
        joint_loaded.row(axis) = tau.transpose();
      }
    }
    arm = joint * map_.transpose();
    per_kg = payload_ ? Eigen::Matrix3Xd((joint_loaded - joint) * map_.transpose()) : Eigen::Matrix3Xd::Zero(3, map_.rows());
  }

 private:
  const Chain<double, Dynamic>& chain_;
  Chain<double, Dynamic> loaded_;
  Workspace<double, Dynamic> ws_;
  Eigen::MatrixXd map_;
  bool payload_;
  double mass_max_;
};

// What is searched for one output: the worst |a . g| over the bounds (or, level, g0 |a_z|), the
// payload at 0 or its maximum (the torque is linear in it).
struct Objective {
  const BaseMotionLimits* bounds;  // null: level and still
  double value(const Eigen::Vector3d& arm, const Eigen::Vector3d& per_kg, double mass_max, bool payload, double* mass) const {
    double best = -1.0;
    for (double m : {0.0, mass_max}) {
      if (m > 0.0 && !payload) continue;
      const Eigen::Vector3d a = arm + m * per_kg;
      const double v = bounds ? worstMagnitude(a, *bounds) : std::abs(a.z()) * level_gravity;
      if (v > best) {
        best = v;
        if (mass) *mass = m;
      }
    }
    return best;
  }
  double level_gravity = kStandardGravity;
};

struct Candidate {
  double value;
  long index;
};

void keepBest(std::vector<Candidate>& best, std::size_t size, Candidate c) {
  if (best.size() < size) {
    best.push_back(c);
  } else if (c.value > best.back().value) {
    best.back() = c;
  } else {
    return;
  }
  std::sort(best.begin(), best.end(), [](const Candidate& x, const Candidate& y) { return x.value > y.value; });
}


// The options, checked before any work (the bounds by checkBounds()).
void checkOptions(int n, const BaseMotionLimits& bounds, const EnvelopeOptions& options) {
  if (const std::string problem = checkBounds(bounds); !problem.empty()) throw ArgumentError(problem);
  if (options.grid < 2 || options.grid > 10000) throw ArgumentError("the grid needs 2 to 10000 points per joint");
  if (options.max_sweep < 1 || options.refine_starts < 0 || options.curve_points < 2)
    throw ArgumentError("the sweep, refinement and curve sizes must be positive");
  if (options.payload_link >= n || (options.payload_link >= 0 && !(options.payload_mass_max >= 0.0 && std::isfinite(options.payload_mass_max))))
    throw ArgumentError("the payload needs a link of the chain and a finite mass of 0 or more");
  if (options.motor_map.size() && (options.motor_map.rows() != n || options.motor_map.cols() != n || !options.motor_map.allFinite()))
    throw ArgumentError("the motor map must be a finite " + std::to_string(n) + " x " + std::to_string(n) + " matrix");
}

// The joint ranges searched: the limits, one turn for a continuous joint.
struct JointRanges {
  Eigen::VectorXd lower, upper;
};
JointRanges searchRanges(const Chain<double, Dynamic>& chain) {
  const int n = chain.size();
  JointRanges r{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    r.lower[i] = chain.lowerLimits()[i];
    r.upper[i] = chain.upperLimits()[i];
    if (!std::isfinite(r.lower[i]) || !std::isfinite(r.upper[i])) {
      if (chain.jointType(i) == JointType::Prismatic)
        throw ArgumentError("joint '" + chain.jointNames()[static_cast<std::size_t>(i)] + "' is prismatic without limits: no range to search");
      r.lower[i] = -M_PI;
      r.upper[i] = M_PI;
    }
  }
  return r;
}

// The outputs as rows of joint torques: the joints, then the motors if a map is given.
Eigen::MatrixXd outputMap(int n, const EnvelopeOptions& options) {
  const int motors = options.motor_map.size() ? n : 0;
  Eigen::MatrixXd map(n + motors, n);
  map.topRows(n).setIdentity();
  if (motors) map.bottomRows(n) = options.motor_map;
  return map;
}

// The sweep's configurations: the grid, or Halton points when the grid is too large.
class SweepPoints {
 public:
  SweepPoints(const JointRanges& ranges, const EnvelopeOptions& options)
      : ranges_(ranges), grid_(options.grid), bases_(primes(static_cast<int>(ranges.lower.size()))) {
    double grid_size = 1.0;
    for (Eigen::Index i = 0; i < ranges.lower.size(); ++i) grid_size *= options.grid;
    full_grid_ = grid_size <= static_cast<double>(options.max_sweep);
    count_ = full_grid_ ? static_cast<long>(grid_size) : options.max_sweep;
  }
  bool fullGrid() const { return full_grid_; }
  long count() const { return count_; }
  Eigen::VectorXd operator()(long k) const {
    const Eigen::Index n = ranges_.lower.size();
    Eigen::VectorXd q(n);
    long rest = k;
    for (Eigen::Index i = 0; i < n; ++i) {
      double t;
      if (full_grid_) {
        t = static_cast<double>(rest % grid_) / (grid_ - 1);
        rest /= grid_;
      } else {
        t = radicalInverse(k + 1, bases_[static_cast<std::size_t>(i)]);
      }
      q[i] = ranges_.lower[i] + (ranges_.upper[i] - ranges_.lower[i]) * t;
    }
    return q;
  }

 private:
  const JointRanges& ranges_;
  int grid_;
  std::vector<int> bases_;
  bool full_grid_ = false;
  long count_ = 0;
};

// The objectives each output is searched for: the worst case over the bounds, level and still,
// and the worst case at each tilt limit of the curve (the last one the bounds' own).
struct Objectives {
  Objective worst, level;
  std::vector<BaseMotionLimits> curve_bounds;
  Objective atTilt(std::size_t t) const { return Objective{&curve_bounds[t]}; }
};
Objectives objectivesFor(const BaseMotionLimits& bounds, const std::vector<double>& curve_tilts) {
  Objectives o{Objective{&bounds}, Objective{nullptr}, {}};
  o.level.level_gravity = bounds.gravity_magnitude;
  for (double tilt : curve_tilts) {
    BaseMotionLimits b = bounds;
    b.tilt_max = tilt;
    o.curve_bounds.push_back(b);
  }
  return o;
}

// Per output, the best sweep points of each objective: where the refinement starts.
struct SweepBest {
  std::vector<std::vector<Candidate>> worst, level, curve;  // curve: output o, tilt t at o * curves + t
};

// Ranks one configuration's torque vectors (3 x outputs, arm and per kg) for every objective.
void rankConfiguration(const Eigen::Matrix3Xd& arm, const Eigen::Matrix3Xd& per_kg, long index, const Evaluator& evaluator,
                       const Objectives& objectives, std::size_t starts, SweepBest& best) {
  const std::size_t curves = objectives.curve_bounds.size();
  for (Eigen::Index o = 0; o < arm.cols(); ++o) {
    const std::size_t out = static_cast<std::size_t>(o);
    keepBest(best.worst[out], starts, {objectives.worst.value(arm.col(o), per_kg.col(o), evaluator.massMax(), evaluator.payload(), nullptr), index});
    keepBest(best.level[out], starts, {objectives.level.value(arm.col(o), per_kg.col(o), evaluator.massMax(), evaluator.payload(), nullptr), index});
    for (std::size_t t = 0; t < curves; ++t) {
      const Objective at_tilt = objectives.atTilt(t);
      keepBest(best.curve[out * curves + t], 1,
               {at_tilt.value(arm.col(o), per_kg.col(o), evaluator.massMax(), evaluator.payload(), nullptr), index});
    }
  }
}

// The sweep, a chunk of configurations per batch: each configuration under e_x, e_y, e_z.
SweepBest sweep(const Evaluator& evaluator, const SweepPoints& points, const Objectives& objectives, const EnvelopeOptions& options) {
  const Chain<double, Dynamic>& chain = evaluator.chain();
  const Eigen::MatrixXd& map = evaluator.map();
  const int n = chain.size();
  const Eigen::Index outputs = map.rows();
  const std::size_t starts = static_cast<std::size_t>(std::max(options.refine_starts, 1));
  SweepBest best;
  best.worst.resize(static_cast<std::size_t>(outputs));
  best.level.resize(static_cast<std::size_t>(outputs));
  best.curve.resize(static_cast<std::size_t>(outputs) * objectives.curve_bounds.size());
  const long chunk = 1024;
  BatchWorkspace<double> batch(chain);
  Eigen::MatrixXd q_batch, tau_batch, tau_loaded;
  Eigen::Matrix3Xd g_batch;
  Eigen::Matrix3Xd arm(3, outputs), per_kg = Eigen::Matrix3Xd::Zero(3, outputs);  // reused per configuration
  for (long first = 0; first < points.count(); first += chunk) {
    const long count = std::min(chunk, points.count() - first);
    q_batch.resize(n, 3 * count);
    g_batch.resize(3, 3 * count);
    tau_batch.resize(n, 3 * count);
    for (long c = 0; c < count; ++c) {
      const Eigen::VectorXd q = points(first + c);
      for (int axis = 0; axis < 3; ++axis) {
        q_batch.col(3 * c + axis) = q;
        g_batch.col(3 * c + axis) = Eigen::Vector3d::Unit(axis);
      }
    }
    if (compensationBatch(chain, batch, q_batch, g_batch, tau_batch) != Status::Ok)
      throw ArgumentError("the chain gives a non-finite compensation in its range");
    if (evaluator.payload()) {
      tau_loaded.resize(n, 3 * count);
      if (compensationBatch(evaluator.loaded(), batch, q_batch, g_batch, tau_loaded) != Status::Ok)
        throw ArgumentError("the chain gives a non-finite compensation in its range");
      tau_loaded -= tau_batch;
    }
    for (long c = 0; c < count; ++c) {
      arm.noalias() = tau_batch.middleCols(3 * c, 3).transpose() * map.transpose();
      if (evaluator.payload()) per_kg.noalias() = tau_loaded.middleCols(3 * c, 3).transpose() * map.transpose();
      rankConfiguration(arm, per_kg, first + c, evaluator, objectives, starts, best);
    }
  }
  return best;
}

// Local refinement: a pattern search, each joint stepped both ways, the steps halved when no step
// improves, down to 1e-9 of the range. Keeps the torque vectors of the last configuration it
// evaluated.
class Refiner {
 public:
  Refiner(Evaluator& evaluator, const SweepPoints& points, const JointRanges& ranges, const EnvelopeOptions& options)
      : evaluator_(evaluator), points_(points), ranges_(ranges), options_(options) {}

  double objectiveAt(const Objective& objective, int o, const Eigen::VectorXd& q, double* mass) {
    evaluator_.vectors(q, arm_, per_kg_);
    ++evaluations_;
    return objective.value(arm_.col(o), per_kg_.col(o), evaluator_.massMax(), evaluator_.payload(), mass);
  }

  // The best configuration found from the sweep's best points `starts`, and its value.
  Eigen::VectorXd bestOf(const Objective& objective, int o, const std::vector<Candidate>& starts, double& value) {
    Eigen::VectorXd best_q = points_(starts.front().index);
    value = -1.0;
    for (std::size_t s = 0; s < starts.size() && (s < static_cast<std::size_t>(options_.refine_starts) || s == 0); ++s) {
      double v = starts[s].value;
      Eigen::VectorXd q = points_(starts[s].index);
      if (options_.refine_starts > 0) q = refine(objective, o, q, v);
      if (v > value) {
        value = v;
        best_q = q;
      }
    }
    return best_q;
  }

  const Eigen::Matrix3Xd& arm() const { return arm_; }
  const Eigen::Matrix3Xd& perKg() const { return per_kg_; }
  long evaluations() const { return evaluations_; }

 private:
  Eigen::VectorXd refine(const Objective& objective, int o, Eigen::VectorXd q, double& value) {
    const Eigen::VectorXd& lower = ranges_.lower;
    const Eigen::VectorXd& upper = ranges_.upper;
    Eigen::VectorXd step = (upper - lower) / (options_.grid - 1);
    value = objectiveAt(objective, o, q, nullptr);
    for (int round = 0; round < 200 && (step.array() > 1e-9 * (upper - lower).array().max(1e-12)).any(); ++round) {
      bool improved = false;
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        for (double direction : {1.0, -1.0}) {
          Eigen::VectorXd trial = q;
          trial[i] = std::clamp(q[i] + direction * step[i], lower[i], upper[i]);
          if (trial[i] == q[i]) continue;
          const double v = objectiveAt(objective, o, trial, nullptr);
          if (v > value) {
            value = v;
            q = trial;
            improved = true;
            break;
          }
        }
      }
      if (!improved) step *= 0.5;
    }
    return q;
  }

  Evaluator& evaluator_;
  const SweepPoints& points_;
  const JointRanges& ranges_;
  const EnvelopeOptions& options_;
  Eigen::Matrix3Xd arm_, per_kg_;
  long evaluations_ = 0;
};

// Output o's worst case: refined from its sweep points, with the base state and payload there,
// the level-and-still case and the curve over tilt limits.
OutputWorstCase worstCaseOf(Refiner& refiner, int o, const BaseMotionLimits& bounds, const Objectives& objectives, const SweepBest& best) {
  const std::size_t out = static_cast<std::size_t>(o), curves = objectives.curve_bounds.size();
  OutputWorstCase result;
  double value = 0.0;
  result.q = refiner.bestOf(objectives.worst, o, best.worst[out], value);
  double mass = 0.0;
  (void)refiner.objectiveAt(objectives.worst, o, result.q, &mass);
  const Eigen::Vector3d a = refiner.arm().col(o) + mass * refiner.perKg().col(o);
  const BestLean up = bestLean(a, bounds), down = bestLean(-a, bounds);
  result.state = up.value >= down.value ? stateFor(a, bounds, up.c) : stateFor(-a, bounds, down.c);
  result.signed_value = a.dot(result.state.g_B);
  result.worst = std::abs(result.signed_value);
  result.payload_mass = mass;
  result.level_q = refiner.bestOf(objectives.level, o, best.level[out], result.level);
  for (std::size_t t = 0; t < curves; ++t) {
    double v = 0.0;
    (void)refiner.bestOf(objectives.atTilt(t), o, best.curve[out * curves + t], v);
    result.curve.push_back(t + 1 == curves ? std::max(v, result.worst) : v);
  }
  return result;
}

}  // namespace

std::string checkBounds(const BaseMotionLimits& b) {
  if (!std::isfinite(b.tilt_max) || !std::isfinite(b.vertical_min) || !std::isfinite(b.vertical_max) || !std::isfinite(b.horizontal_max) ||
      !std::isfinite(b.gravity_magnitude))
    return "the base motion bounds must be finite numbers";
  if (b.tilt_max < 0.0) return "the tilt limit must be 0 or more";
  if (b.tilt_max > M_PI / 2 + 1e-12) return "the tilt limit must be at most 90 degrees";
  if (b.horizontal_max < 0.0) return "the horizontal acceleration limit must be 0 or more";
  if (b.vertical_min > b.vertical_max) return "the vertical acceleration's minimum is above its maximum";
  if (!(b.gravity_magnitude > 0.0)) return "gravity must be positive";
  const double largest = 1e6;  // m/s^2: beyond this the numbers are not a base motion
  if (std::abs(b.vertical_min) > largest || std::abs(b.vertical_max) > largest || b.horizontal_max > largest)
    return "accelerations beyond 1e6 m/s^2 are not a base motion";
  return "";
}

double worstMagnitude(const Eigen::Vector3d& a, const BaseMotionLimits& bounds) noexcept {
  return std::max(bestLean(a, bounds).value, bestLean(-a, bounds).value);
}

WorstBaseState maximizeOverBaseMotion(const Eigen::Vector3d& a, const BaseMotionLimits& bounds) noexcept {
  return stateFor(a, bounds, bestLean(a, bounds).c);
}

Envelope actuatorEnvelope(const Chain<double, Dynamic>& chain, const BaseMotionLimits& bounds, const EnvelopeOptions& options) {
  const int n = chain.size();
  checkOptions(n, bounds, options);
  const JointRanges ranges = searchRanges(chain);
  Evaluator evaluator(chain, options, outputMap(n, options));
  const SweepPoints points(ranges, options);
  Envelope out;
  out.full_grid = points.fullGrid();
  out.swept = points.count();
  for (int k = 0; k < options.curve_points; ++k) out.curve_tilts.push_back(bounds.tilt_max * k / (options.curve_points - 1));
  const Objectives objectives = objectivesFor(bounds, out.curve_tilts);
  const SweepBest best = sweep(evaluator, points, objectives, options);
  Refiner refiner(evaluator, points, ranges, options);
  for (int o = 0; o < evaluator.map().rows(); ++o) (o < n ? out.joints : out.motors).push_back(worstCaseOf(refiner, o, bounds, objectives, best));
  out.refine_evaluations = refiner.evaluations();
  return out;
}

}  // namespace gravcomp

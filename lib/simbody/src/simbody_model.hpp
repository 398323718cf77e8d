#pragma once
// Private to the harness: a URDF tree as a Simbody multibody on a prescribed moving base, built
// by this code straight from urdfdom. SimbodyArm (ground truth) and SimbodyPlant (dynamics)
// both start from it. Include only from files compiled without NDEBUG (docs/design.md §4).

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Simbody.h>

#include "gravcomp/chain_spec.hpp"
#include "gravcomp/simbody/base_motion.hpp"
#include "gravcomp/simbody/harness.hpp"

namespace urdf {
class Link;
class ModelInterface;
}

namespace gravcomp::simbody::detail {

struct HarnessChain;

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v);
Eigen::Vector3d toEigen(const SimTK::Vec3& v);
Eigen::Matrix3d toEigen(const SimTK::Rotation& r);
/// Simbody's exception texts span several lines; messages here are one line.
std::string firstWords(const std::exception& e);

struct SimbodyModel {
  std::string source;
  BaseTrajectory motion;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity;
  SimTK::MobilizedBody base;
  std::vector<SimTK::MobilizedBody> chain;  ///< root to tip
  std::vector<bool> slides;                 ///< per chain joint: prismatic
  std::vector<std::string> names;           ///< chain joint names
  std::vector<double> effort;               ///< chain joint effort limits (URDF; infinity where none)
  std::vector<double> lower, upper;         ///< chain joint limits (URDF; infinite where none)
  std::map<std::string, SimTK::MobilizedBody> links;  ///< every link below the base (and the base's own) by name: its body
  std::string tip;                          ///< the chain's tip link (the tool point is its origin)
  double gravity_magnitude = kStandardGravity;

  /// Builds the base, the chain with what hangs from it, and gravity (not yet realized). The
  /// chain (base link, joints, tip) and the folded joints are this harness's own reading
  /// (urdf_reading.hpp), checked against the loader's. Throws HarnessError.
  void build(const UrdfDocument& document, const BaseTrajectory& base_motion, const ChainChoice& choice, double gravity);
  /// The file's text, named '<path>' in messages. Throws HarnessError.
  static UrdfDocument read(const std::string& urdf_path);

  [[noreturn]] void fail(const std::string& what) const;
  /// The sensor readings and base state at the realized (Acceleration) state.
  SensorReading sensor(const SimTK::State& s, const SensorMount& mount) const;
  BaseState baseState(const SimTK::State& s) const;

 private:
  void buildBase();
  void checkSameChain(const ChainSpec& spec, const HarnessChain& own) const;
  SimTK::MassProperties massProperties(const urdf::Link& link) const;
  void addBodies(const urdf::ModelInterface& model, const std::string& base_link, const std::vector<std::string>& path_links,
                 const std::map<std::string, double>& folded);
};

}  // namespace gravcomp::simbody::detail

// gravcomp-validate: a user's proof that libgravcomp fits their robot. Sweeps poses and base
// motions and compares static gravity (SG), dynamic gravity (DG) and the exact rotating-base term
// with Simbody's hold torque for the same URDF.
//
//   gravcomp-validate [--urdf FILE] [--tip LINK] [--base LINK] [--strict] [--folded NAME=VALUE,...] [--poses N] [--seed S]
//                     [--sensor-pos x,y,z] [--sensor-rpy r,p,y] [--motion SPEC] [--scenario FILE]

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "command_line.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"
#include "sweep.hpp"
#include "urdf_arguments.hpp"

namespace {

using gravcomp::cli::UsageError;
using gravcomp::validation::Errors;

constexpr double kExact = 1e-9;  // docs/design.md §2: agreement to 1e-9 relative

const char* kUsage =
    "usage: gravcomp-validate [--urdf FILE] [--tip LINK] [--base LINK] [--strict] [--folded NAME=VALUE,...]\n"
    "                         [--poses N] [--seed S]\n"
    "                         [--sensor-pos x,y,z] [--sensor-rpy r,p,y] [--motion SPEC] [--scenario FILE]\n"
    "Compares SG, DG and the exact rotating-base term with Simbody's hold torque (default: RAVEN II left arm).\n"
    "--motion / --scenario add your own base motion to the table (syntax: see base_motion.hpp).\n";

struct NamedMotion {
  std::string spec;
  gravcomp::simbody::BaseTrajectory motion;
};

std::vector<NamedMotion> standardMotions() {
  std::vector<NamedMotion> out;
  for (const char* spec : {"still", "accel a=[2,-1,3]", "vehicle", "elevator", "heave", "parabolic",
                           "tilt axis=x deg=20", "tilt axis=y deg=20", "rock axis=x min=10 max=20 freq=1",
                           "turn rate=0.3 radius=5", "ship"})
    out.push_back({spec, gravcomp::simbody::parseMotion(spec)});
  return out;
}

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e %%", 100.0 * share);
  return text;
}

Eigen::Vector3d vectorOption(const gravcomp::cli::CommandLine& options, const std::string& name,
                             const Eigen::Vector3d& fallback) {
  if (!options.count(name)) return fallback;
  const auto v = gravcomp::cli::parseNumbers(name, options.at(name), 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

int positiveInt(const gravcomp::cli::CommandLine& options, const std::string& name, int fallback) {
  if (!options.count(name)) return fallback;
  const double v = gravcomp::cli::parseNumbers(name, options.at(name), 1)[0];
  if (v < 1 || v > 100000 || v != std::floor(v)) throw UsageError("--" + name + " must be a whole number from 1 to 100000");
  return static_cast<int>(v);
}

// Motions of the main table; returns false when a required check failed.
bool motionTable(const gravcomp::Chain<double, gravcomp::Dynamic>& chain, const std::string& urdf,
                 const gravcomp::simbody::HarnessOptions& harness, const std::vector<NamedMotion>& motions,
                 gravcomp::validation::Sweep sweep) {
  sweep.times = {0.0, 0.25, 0.8, 1.7, 3.1, 6.4, 11.3, 27.9, 41.6};
  std::printf("\n## Largest error against Simbody's hold torque (%zu poses x %zu times per motion)\n\n",
              sweep.poses.size(), sweep.times.size());
  std::printf("| motion | base | max hold | SG error | SG share | DG error | DG share | exact error | exact share |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  bool ok = true;
  for (const NamedMotion& m : motions) {
    gravcomp::simbody::SimbodyArm truth(urdf, m.motion, harness);
    const Errors e = gravcomp::validation::compare(chain, truth, sweep);
    const bool turns = m.motion.turns();
    // DG must be exact when the base does not turn (translation, static tilt); the exact term always.
    const bool pass = e.exact_share <= kExact && (turns || e.dg_share <= kExact);
    ok = ok && pass;
    std::printf("| %s | %s | %.4g | %.3e | %s | %.3e | %s | %.3e | %s |%s\n", m.spec.c_str(),
                turns ? "turning" : m.motion.rotates() ? "static tilt" : "translation",
                e.hold, e.sg, percent(e.sg_share).c_str(), e.dg, percent(e.dg_share).c_str(), e.exact,
                percent(e.exact_share).c_str(), pass ? "" : " FAIL");
  }
  std::printf("\nErrors in N m (N for prismatic joints); share = error / max(1, largest |hold torque|).\n");
  return ok;
}

void rockingTable(const gravcomp::Chain<double, gravcomp::Dynamic>& chain, const std::string& urdf,
                  const gravcomp::simbody::HarnessOptions& harness, gravcomp::validation::Sweep sweep) {
  const std::vector<double> frequencies = {0.1, 0.25, 0.5, 1.0, 2.0};
  const std::vector<double> amplitudes = {1.0, 2.5, 5.0, 10.0};
  if (sweep.poses.size() > 6) sweep.poses.resize(6);
  std::printf("\n## DG error on a rocking base (angle about x = 15 deg + A sin(2 pi f t)): largest share of the hold torque\n\n");
  std::printf("| A \\ f |");
  for (double f : frequencies) std::printf(" %.2g Hz |", f);
  std::printf("\n|---|");
  for (std::size_t k = 0; k < frequencies.size(); ++k) std::printf("---|");
  std::printf("\n");
  for (double a : amplitudes) {
    std::printf("| %.3g deg |", a);
    for (double f : frequencies) {
      char spec[128];
      std::snprintf(spec, sizeof spec, "rock axis=x min=%.17g max=%.17g freq=%.17g", 15.0 - a, 15.0 + a, f);
      gravcomp::simbody::SimbodyArm truth(urdf, gravcomp::simbody::parseMotion(spec), harness);
      sweep.times.clear();
      for (int k = 0; k < 8; ++k) sweep.times.push_back(k / (8.0 * f));
      const Errors e = gravcomp::validation::compare(chain, truth, sweep);
      std::printf(" %s |", percent(e.dg_share).c_str());
    }
    std::printf("\n");
  }
  std::printf("\nDG ignores the base's angular acceleration (grows with A f^2) and rate (A^2 f^2); the exact term does not.\n");
}

// The simulated counterpart of thesis Figs. 5.1-5.2: the RAVEN at home on a static tilt.
void ravenTiltTable(const gravcomp::Chain<double, gravcomp::Dynamic>& chain, const std::string& urdf,
                    const gravcomp::simbody::HarnessOptions& harness, gravcomp::validation::Sweep sweep) {
  sweep.poses = {gravcomp::raven::home()};
  sweep.times = {0.0};
  std::printf("\n## RAVEN II at home on a static tilt: hold torque and the SG error (thesis Figs. 5.1-5.2)\n\n");
  std::printf("| axis | tilt | hold J1 | hold J2 | hold J3 | SG err J1 | SG err J2 | SG err J3 | SG RMS / hold RMS | DG max err |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
  Eigen::VectorXd sg(chain.size()), dg(chain.size());
  for (const char* axis : {"x", "y"}) {
    for (int deg : {0, 5, 10, 15, 20, 25}) {
      const std::string spec = std::string("tilt axis=") + axis + " deg=" + std::to_string(deg);
      gravcomp::simbody::SimbodyArm truth(urdf, gravcomp::simbody::parseMotion(spec), harness);
      const Eigen::VectorXd hold = truth.holdTorque(0.0, gravcomp::raven::home());
      const auto reading = truth.sensor(0.0, sweep.sensor);
      const gravcomp::Status sg_status = gravcomp::compensation(chain, workspace, gravcomp::raven::home(),
                                                                 gravcomp::levelGravity(sweep.level_gravity), sg);
      const gravcomp::Status dg_status = gravcomp::compensation(
          chain, workspace, gravcomp::raven::home(), gravcomp::apparentGravity<double>(reading.specific_force, sweep.sensor.rotation), dg);
      if (sg_status != gravcomp::Status::Ok || dg_status != gravcomp::Status::Ok)
        throw std::runtime_error("cannot compute the RAVEN's torques on a " + std::to_string(deg) + " deg tilt");
      const Eigen::VectorXd err = sg - hold;
      const double rms_ratio = hold.norm() > 0 ? err.norm() / hold.norm() : 0.0;
      std::printf("| %s | %d deg | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.1f %% | %.1e |\n", axis, deg, hold[0], hold[1],
                  hold[2], err[0], err[1], err[2], 100.0 * rms_ratio, (dg - hold).cwiseAbs().maxCoeff());
    }
  }
  std::printf("\nJ1, J2 in N m, J3 in N. The SG error grows with the tilt; DG stays exact.\n");
}

int run(int argc, char** argv) {
  const auto options = gravcomp::cli::parseOptions(
      argc, argv,
      {"urdf", "tip", "base", "strict", "folded", "poses", "seed", "sensor-pos", "sensor-rpy", "motion", "scenario", "help"},
      gravcomp::cli::kUrdfFlags, {"folded"});
  if (options.count("help")) {
    std::cout << kUsage;
    return 0;
  }
  const std::string urdf = options.count("urdf") ? options.at("urdf") : GRAVCOMP_DEFAULT_URDF;
  const gravcomp::UrdfOptions urdf_options = gravcomp::cli::urdfOptions(options);
  gravcomp::simbody::HarnessOptions harness;  // the harness asks the loader for the same chain
  harness.tip = urdf_options.tip;
  harness.base = urdf_options.base;
  harness.strict = urdf_options.strict;
  harness.folded = gravcomp::cli::foldedPositions(options);
  auto chain = gravcomp::loadUrdf<double, gravcomp::Dynamic>(urdf, urdf_options);
  gravcomp::cli::applyFoldedPositions(chain, harness.folded);

  gravcomp::validation::Sweep sweep;
  sweep.poses = gravcomp::validation::randomPoses(chain, positiveInt(options, "poses", 12),
                                                static_cast<unsigned>(positiveInt(options, "seed", 1)));
  sweep.sensor.position = vectorOption(options, "sensor-pos", Eigen::Vector3d(0.12, -0.05, -0.08));
  const Eigen::Vector3d rpy = vectorOption(options, "sensor-rpy", Eigen::Vector3d(0.0, 0.0, 0.0));
  sweep.sensor.rotation = gravcomp::rotationFromRpy(rpy[0], rpy[1], rpy[2]);

  std::vector<NamedMotion> motions = standardMotions();
  if (options.count("motion")) motions.push_back({options.at("motion"), gravcomp::simbody::parseMotion(options.at("motion"))});
  if (options.count("scenario"))
    motions.push_back({"scenario " + options.at("scenario"), gravcomp::simbody::loadScenario(options.at("scenario"))});

  std::printf("# gravcomp-validate: %s (%d joints", gravcomp::printable(urdf).c_str(), chain.size());
  for (const auto& name : chain.jointNames()) std::printf(" %s", gravcomp::printable(name).c_str());
  std::printf("); sensor at [%g, %g, %g] m in the base frame\n", sweep.sensor.position.x(), sweep.sensor.position.y(),
              sweep.sensor.position.z());

  const bool ok = motionTable(chain, urdf, harness, motions, sweep);
  rockingTable(chain, urdf, harness, sweep);
  const bool raven = gravcomp::raven::isRavenArm(chain);
  if (raven) ravenTiltTable(chain, urdf, harness, sweep);
  std::printf("\n%s: DG exact when the base does not turn, the exact term under every motion (limit %.0e relative)\n",
              ok ? "PASS" : "FAIL", kExact);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return gravcomp::cli::runReportingErrors("gravcomp-validate", &run, argc, argv); }

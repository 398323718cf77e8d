#pragma once
// Private to the plant: the payloads of tool changes, as real mass. Simbody fixes a system's
// topology once it is realized, so every payload is built before the run: a body on a free
// mobilizer from the base, locked while it is off the arm, and a weld to its link, disabled until
// it is attached. Attaching places the body on the link, moving with it, unlocks it and enables
// the weld; detaching disables the weld and locks the body where it is.

#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "gravcomp/simbody/plant.hpp"
#include "simbody_model.hpp"

namespace gravcomp::simbody::detail {

class Payloads {
 public:
  /// Before the topology is realized. Throws HarnessError for more than kMaxAttachments, a link
  /// the model does not have, a mass that is not positive and finite, a centre of mass that is not
  /// finite, or a detach time not after the attach time.
  void build(SimbodyModel& model, const std::vector<Attachment>& attachments);
  /// Whether some payload is to go on or come off at time t.
  bool due(double t) const;
  /// Attaches and detaches what is due at t (an Instance-stage change: restart the integrator).
  void update(const SimbodyModel& model, SimTK::State& s, double t);
  /// Each payload on exactly when attach_time <= t < detach_time (a reset to time t).
  void place(const SimbodyModel& model, SimTK::State& s, double t);
  /// The generalized forces at the chain's joints that hold the attached payloads at rest
  /// relative to the base: J^T m (a - g) at each, a the acceleration of the base-fixed point there.
  /// `s` realized to Acceleration.
  Eigen::VectorXd holdTorque(const SimbodyModel& model, const SimTK::State& s) const;

  const std::vector<Attachment>& list() const { return list_; }
  bool attached(std::size_t k) const { return k < payloads_.size() && payloads_[k].on; }
  int joint(std::size_t k) const { return k < payloads_.size() ? payloads_[k].joint : -1; }

 private:
  struct Payload {
    Attachment spec;
    SimTK::MobilizedBody body, link;
    SimTK::Constraint::Weld weld;
    int joint = -1;  // the chain joint that carries `link`
    bool on = false;
  };
  // On from attach_time to detach_time; a clock summed from steps falls short of a whole time by
  // rounding, hence the nanosecond.
  static bool wanted(const Payload& p, double t) { return p.spec.attach_time <= t + 1e-9 && t + 1e-9 < p.spec.detach_time; }
  static void attach(const SimbodyModel& model, SimTK::State& s, Payload& p);
  static void detach(SimTK::State& s, Payload& p);

  std::vector<Payload> payloads_;
  std::vector<Attachment> list_;
};

}  // namespace gravcomp::simbody::detail

// Payloads of tool changes: free bodies locked away, welded to their links while attached.
// Compiled without NDEBUG (see lib/CMakeLists.txt), as the rest of the harness.

#include "payloads.hpp"

#include <cmath>
#include <string>

namespace gravcomp::simbody::detail {
namespace {

// The chain joint whose moving link `body` is or hangs from (fixed below it); -1 for the base.
int carryingJoint(const SimbodyModel& model, SimTK::MobilizedBody body) {
  while (!body.isGround()) {
    for (std::size_t i = 0; i < model.chain.size(); ++i)
      if (model.chain[i].getMobilizedBodyIndex() == body.getMobilizedBodyIndex()) return static_cast<int>(i);
    if (body.getMobilizedBodyIndex() == model.base.getMobilizedBodyIndex()) return -1;
    body = body.getParentMobilizedBody();
  }
  return -1;
}

std::string named(const Attachment& a) { return "the payload attached at t = " + std::to_string(a.attach_time) + " s on '" + a.where + "'"; }

}  // namespace

void Payloads::build(SimbodyModel& model, const std::vector<Attachment>& attachments) {
  if (attachments.size() > static_cast<std::size_t>(kMaxAttachments))
    throw HarnessError("plant: at most " + std::to_string(kMaxAttachments) + " attachments, not " + std::to_string(attachments.size()));
  for (const Attachment& a : attachments) {
    const std::string link = a.where == "tool" ? model.tip : a.where;
    const auto found = model.links.find(link);
    if (found == model.links.end()) throw HarnessError("plant: " + named(a) + ": no link '" + a.where + "' on the arm");
    if (!(a.mass > 0) || !std::isfinite(a.mass)) throw HarnessError("plant: " + named(a) + ": the mass must be positive and finite");
    if (!a.com.allFinite()) throw HarnessError("plant: " + named(a) + ": the centre of mass must be finite");
    if (!std::isfinite(a.attach_time) || !(a.detach_time > a.attach_time))
      throw HarnessError("plant: " + named(a) + ": it must be attached at a finite time before it is detached");
    Payload p;
    p.spec = a;
    p.link = found->second;
    p.joint = carryingJoint(model, p.link);
    // A point mass; Simbody wants some inertia on a free body: a 1 mm ball's.
    const double r2 = 0.4 * 1e-6;
    const SimTK::Body::Rigid body(SimTK::MassProperties(a.mass, SimTK::Vec3(0), SimTK::Inertia(a.mass * r2)));
    p.body = SimTK::MobilizedBody::Free(model.base, SimTK::Transform(), body, SimTK::Transform());
    p.weld = SimTK::Constraint::Weld(p.link, SimTK::Transform(toSimTK(a.com)), p.body, SimTK::Transform());
    p.weld.setDisabledByDefault(true);
    payloads_.push_back(p);
  }
  list_ = attachments;
}

bool Payloads::due(double t) const {
  for (const Payload& p : payloads_)
    if (p.on != wanted(p, t)) return true;
  return false;
}

void Payloads::update(const SimbodyModel& model, SimTK::State& s, double t) {
  for (Payload& p : payloads_) {
    if (!p.on && wanted(p, t)) attach(model, s, p);
    else if (p.on && !wanted(p, t)) detach(s, p);
  }
}

void Payloads::place(const SimbodyModel& model, SimTK::State& s, double t) {
  for (Payload& p : payloads_) {
    if (p.on) detach(s, p);
    if (wanted(p, t)) attach(model, s, p);
    else p.body.lock(s, SimTK::Motion::Position);
  }
}

// On the link at its place, moving with it, then welded there: the weld starts satisfied.
void Payloads::attach(const SimbodyModel& model, SimTK::State& s, Payload& p) {
  model.system.realize(s, SimTK::Stage::Velocity);
  const SimTK::Vec3 com = toSimTK(p.spec.com);
  const SimTK::Transform ground_base = model.base.getBodyTransform(s);
  const SimTK::Transform ground_payload = p.link.getBodyTransform(s) * SimTK::Transform(com);
  const SimTK::Transform base_payload = ~ground_base * ground_payload;
  // Its velocity relative to the base, in the base's frame (the free mobilizer's u).
  const SimTK::Vec3 angular = ~ground_base.R() * (p.link.getBodyAngularVelocity(s) - model.base.getBodyAngularVelocity(s));
  const SimTK::Vec3 linear = ~ground_base.R() * (p.link.findStationVelocityInGround(s, com) -
                                                  model.base.findStationVelocityInGround(s, base_payload.p()));
  p.body.unlock(s);
  p.body.setQToFitTransform(s, base_payload);
  p.body.setUToFitVelocity(s, SimTK::SpatialVec(angular, linear));
  p.weld.enable(s);
  p.on = true;
}

void Payloads::detach(SimTK::State& s, Payload& p) {
  p.weld.disable(s);
  p.body.lock(s, SimTK::Motion::Position);
  p.on = false;
}

Eigen::VectorXd Payloads::holdTorque(const SimbodyModel& model, const SimTK::State& s) const {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.chain.size()));
  const SimTK::Vec3 g(0, 0, -model.gravity_magnitude);
  for (const Payload& p : payloads_) {
    if (!p.on) continue;
    const SimTK::Vec3 com = toSimTK(p.spec.com);
    const SimTK::Vec3 in_base = ~model.base.getBodyTransform(s) * p.link.findStationLocationInGround(s, com);
    const SimTK::Vec3 force = p.spec.mass * (model.base.findStationAccelerationInGround(s, in_base) - g);
    SimTK::Vector generalized;
    model.matter.multiplyByStationJacobianTranspose(s, p.link.getMobilizedBodyIndex(), com, force, generalized);
    for (std::size_t i = 0; i < model.chain.size(); ++i)
      tau[static_cast<Eigen::Index>(i)] += generalized[model.chain[i].getFirstUIndex(s)];
  }
  return tau;
}

}  // namespace gravcomp::simbody::detail

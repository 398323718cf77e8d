#include "gravcomp/simbody/signal.hpp"

#include <cmath>

namespace gravcomp::simbody {
namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}

Signal Signal::constant(double value) { return linear(0.0, value); }

Signal Signal::linear(double rate, double value_at_zero) {
  Signal s;
  Term term;
  term.kind = Term::Kind::Polynomial;
  term.c0 = value_at_zero;
  term.c1 = rate;
  s.terms_.push_back(term);
  return s;
}

Signal Signal::sinusoid(double amplitude, double frequency_hz, double phase_rad) {
  Signal s;
  Term term;
  term.kind = Term::Kind::Sine;
  term.amplitude = amplitude;
  term.omega = kTwoPi * frequency_hz;
  term.phase = phase_rad;
  s.terms_.push_back(term);
  return s;
}

Signal Signal::accelerationSegments(const std::vector<std::pair<double, double>>& segments) {
  Signal s;
  Term term;
  term.kind = Term::Kind::Segments;
  term.segments = segments;
  s.terms_.push_back(term);
  return s;
}

Signal& Signal::operator+=(const Signal& other) {
  terms_.insert(terms_.end(), other.terms_.begin(), other.terms_.end());
  return *this;
}

void Signal::evaluate(const Term& term, double t, double out[3]) {
  switch (term.kind) {
    case Term::Kind::Polynomial:
      out[0] = term.c0 + term.c1 * t;
      out[1] = term.c1;
      out[2] = 0.0;
      return;
    case Term::Kind::Sine: {
      const double angle = term.omega * t + term.phase;
      out[0] = term.amplitude * std::sin(angle);
      out[1] = term.amplitude * term.omega * std::cos(angle);
      out[2] = -term.amplitude * term.omega * term.omega * std::sin(angle);
      return;
    }
    case Term::Kind::Segments: {
      // Integrate segment by segment; before t = 0 the signal rests at 0.
      double x = 0.0, v = 0.0, start = 0.0;
      out[0] = out[1] = out[2] = 0.0;
      if (t < 0.0) return;
      for (const auto& [duration, accel] : term.segments) {
        const double end = start + duration;
        const double dt = std::min(t, end) - start;
        if (t < end) {
          out[0] = x + v * dt + 0.5 * accel * dt * dt;
          out[1] = v + accel * dt;
          out[2] = accel;
          return;
        }
        x += v * duration + 0.5 * accel * duration * duration;
        v += accel * duration;
        start = end;
      }
      out[0] = x + v * (t - start);
      out[1] = v;
      out[2] = 0.0;
      return;
    }
  }
}

double Signal::evaluate(double t, int derivative) const {
  double sum = 0.0, out[3];
  for (const Term& term : terms_) {
    evaluate(term, t, out);
    sum += out[derivative];
  }
  return sum;
}

double Signal::value(double t) const { return evaluate(t, 0); }
double Signal::rate(double t) const { return evaluate(t, 1); }
double Signal::acceleration(double t) const { return evaluate(t, 2); }

bool Signal::isConstant() const {
  for (const Term& term : terms_) {
    if (term.kind == Term::Kind::Polynomial && term.c1 != 0.0) return false;
    if (term.kind == Term::Kind::Sine && term.amplitude != 0.0 && term.omega != 0.0) return false;
    if (term.kind == Term::Kind::Segments)
      for (const auto& segment : term.segments)
        if (segment.second != 0.0 && segment.first > 0.0) return false;
  }
  return true;
}

}  // namespace gravcomp::simbody

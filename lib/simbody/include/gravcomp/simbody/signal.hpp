#pragma once
// Signal: a scalar function of time with exact first and second derivatives, built as a sum of
// simple terms. Base motions are made of them (positions in m, angles in rad, time in s).

#include <utility>
#include <vector>

namespace gravcomp::simbody {

class Signal {
 public:
  Signal() = default;  // zero everywhere

  static Signal constant(double value);
  /// value + rate * t.
  static Signal linear(double rate, double value_at_zero = 0.0);
  /// amplitude * sin(2 pi frequency t + phase).
  static Signal sinusoid(double amplitude, double frequency_hz, double phase_rad = 0.0);
  /// Starts at 0 with rate 0; the second derivative is piecewise constant: each segment is
  /// (duration s, second derivative). After the last segment the rate stays as it ended.
  static Signal accelerationSegments(const std::vector<std::pair<double, double>>& segments);

  Signal& operator+=(const Signal& other);
  friend Signal operator+(Signal a, const Signal& b) { return a += b; }

  double value(double t) const;
  double rate(double t) const;          ///< d/dt
  double acceleration(double t) const;  ///< d^2/dt^2
  bool isZero() const { return terms_.empty(); }
  /// True when the signal never changes (its rate is zero at all times).
  bool isConstant() const;

 private:
  struct Term {
    enum class Kind { Polynomial, Sine, Segments } kind = Kind::Polynomial;
    double c0 = 0, c1 = 0;                             // polynomial: c0 + c1 t
    double amplitude = 0, omega = 0, phase = 0;        // sine
    std::vector<std::pair<double, double>> segments;   // (duration, acceleration)
  };
  // value, rate and acceleration of one term
  static void evaluate(const Term& term, double t, double out[3]);
  double evaluate(double t, int derivative) const;

  std::vector<Term> terms_;
};

}  // namespace gravcomp::simbody

// Named base motions and their text specs.

#include "gravcomp/simbody/base_motion.hpp"

#include "gravcomp/number_list.hpp"
#include "gravcomp/text.hpp"
#include "gravcomp/types.hpp"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace gravcomp::simbody {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = kStandardGravity;
double radians(double degrees) { return degrees * kPi / 180.0; }

// A scenario file holds a few lines of specs; the cap keeps /dev/zero and the like out.
constexpr std::size_t kMaxScenarioBytes = std::size_t(16) << 20;

// key=value pairs of one spec, with typed getters that check ranges and record what was used.
class Parameters {
 public:
  Parameters(std::string motion, std::map<std::string, std::string> values)
      : motion_(std::move(motion)), values_(std::move(values)) {}

  std::vector<double> numbers(const std::string& key, std::vector<double> fallback) {
    used_.insert(key);
    const auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    std::string text = it->second;
    if (!text.empty() && text.front() == '[') {
      if (text.back() != ']') fail(key, "an unclosed [");
      text = text.substr(1, text.size() - 2);
    }
    std::vector<double> out;
    std::string bad;
    if (!parseNumberList(text, out, bad)) fail(key, "'" + bad + "', which is not a finite number");
    return out;
  }

  double number(const std::string& key, double fallback) {
    const auto v = numbers(key, {fallback});
    if (v.size() != 1) fail(key, "a list where one number is expected");
    return v[0];
  }
  double positive(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (v <= 0) fail(key, std::to_string(v) + ", which must be positive");
    return v;
  }
  double nonNegative(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (v < 0) fail(key, std::to_string(v) + ", which must not be negative");
    return v;
  }
  Eigen::Vector3d vector(const std::string& key, const Eigen::Vector3d& fallback) {
    const auto v = numbers(key, {fallback.x(), fallback.y(), fallback.z()});
    if (v.size() != 3) fail(key, std::to_string(v.size()) + " numbers where 3 are expected");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  Eigen::Vector3d axis(const std::string& key, const std::string& fallback) {
    used_.insert(key);
    const auto it = values_.find(key);
    const std::string text = it == values_.end() ? fallback : it->second;
    if (text == "x") return Eigen::Vector3d::UnitX();
    if (text == "y") return Eigen::Vector3d::UnitY();
    if (text == "z") return Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d v = vector(key, Eigen::Vector3d::Zero());
    if (v.norm() < 1e-12) fail(key, "a zero axis");
    return v.normalized();
  }
  /// Lists of amplitudes and frequencies of equal length, frequencies positive.
  std::vector<std::pair<double, double>> sines(const std::string& amp_key, const std::string& freq_key,
                                               std::vector<double> amp, std::vector<double> freq) {
    amp = numbers(amp_key, amp);
    freq = numbers(freq_key, freq);
    if (amp.size() != freq.size())
      fail(freq_key, std::to_string(freq.size()) + " frequencies for " + std::to_string(amp.size()) + " amplitudes");
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < amp.size(); ++i) {
      if (freq[i] <= 0) fail(freq_key, "a frequency that is not positive");
      out.emplace_back(amp[i], freq[i]);
    }
    return out;
  }

  void checkAllUsed() const {
    for (const auto& [key, value] : values_)
      if (!used_.count(key)) throw MotionError("motion '" + motion_ + "': unknown parameter '" + key + "'");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw MotionError("motion '" + motion_ + "': parameter " + key + " is " + what);
  }

 private:
  std::string motion_;
  std::map<std::string, std::string> values_;
  std::set<std::string> used_;
};

RotationStage stage(const Eigen::Vector3d& axis, const Eigen::Vector3d& pivot, Signal angle) {
  RotationStage s;
  s.axis = axis;
  s.pivot = pivot;
  s.angle = std::move(angle);
  return s;
}

using Builder = std::function<BaseTrajectory(Parameters&)>;

const std::map<std::string, Builder>& builders() {
  static const std::map<std::string, Builder> table = {
      {"still", [](Parameters&) { return BaseTrajectory{}; }},
      {"accel",
       [](Parameters& p) {
         const Eigen::Vector3d a = p.vector("a", Eigen::Vector3d(1.0, 0.0, 0.0));
         BaseTrajectory m;
         for (int k = 0; k < 3; ++k) m.translation[k] = Signal::accelerationSegments({{1e30, a[k]}});
         return m;
       }},
      {"vehicle",
       [](Parameters& p) {
         const Eigen::Vector3d axis = p.axis("axis", "x");
         const double accel = p.positive("accel", 3.0), time = p.positive("accel_time", 4.0);
         const double cruise = p.nonNegative("cruise", 3.0), brake = p.positive("brake", 6.0);
         BaseTrajectory m;
         const std::vector<std::pair<double, double>> profile = {{time, accel}, {cruise, 0.0}, {accel * time / brake, -brake}};
         for (int k = 0; k < 3; ++k) {
           std::vector<std::pair<double, double>> scaled = profile;
           for (auto& segment : scaled) segment.second *= axis[k];
           m.translation[k] = Signal::accelerationSegments(scaled);
         }
         return m;
       }},
      {"elevator",
       [](Parameters& p) {
         const double accel = p.positive("accel", 1.5), time = p.positive("accel_time", 2.0);
         const double cruise = p.nonNegative("cruise", 4.0);
         BaseTrajectory m;
         m.translation[2] = Signal::accelerationSegments({{time, accel}, {cruise, 0.0}, {time, -accel}});
         return m;
       }},
      {"heave",
       [](Parameters& p) {
         BaseTrajectory m;
         for (const auto& [amp, freq] : p.sines("amp", "freq", {0.5}, {0.2})) m.translation[2] += Signal::sinusoid(amp, freq);
         return m;
       }},
      {"parabolic",
       [](Parameters& p) {
         // Specific force in g along z; vertical acceleration = (f - 1) g.
         const double high = p.number("high", 1.8), low = p.number("low", 0.0);
         const double pull = p.positive("pull", 20.0), floating = p.positive("float", 20.0);
         if (low < 0.0 || high < low) p.fail("low", "outside 0 <= low <= high");
         BaseTrajectory m;
         m.translation[2] = Signal::accelerationSegments(
             {{pull, (high - 1.0) * kG}, {floating, (low - 1.0) * kG}, {pull, (high - 1.0) * kG}});
         return m;
       }},
      {"tilt",
       [](Parameters& p) {
         BaseTrajectory m;
         m.rotations.push_back(stage(p.axis("axis", "x"), p.vector("pivot", Eigen::Vector3d::Zero()),
                                     Signal::constant(radians(p.number("deg", 20.0)))));
         return m;
       }},
      {"rock",
       [](Parameters& p) {
         const double low = p.number("min", 10.0), high = p.number("max", 20.0), freq = p.positive("freq", 1.0);
         if (high < low) p.fail("max", "below min");
         BaseTrajectory m;
         m.rotations.push_back(stage(p.axis("axis", "x"), p.vector("pivot", Eigen::Vector3d::Zero()),
                                     Signal::constant(radians(0.5 * (low + high))) +
                                         Signal::sinusoid(radians(0.5 * (high - low)), freq)));
         return m;
       }},
      {"turn",
       [](Parameters& p) {
         const double rate = p.number("rate", 0.3), radius = p.nonNegative("radius", 5.0);
         BaseTrajectory m;
         m.rotations.push_back(stage(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.0, radius, 0.0), Signal::linear(rate)));
         return m;
       }},
      {"tilt-steps",
       [](Parameters& p) {
         // Held tilts about x then y, each for `hold` s, with smooth moves of `move` s between them
         // (half the move speeding up, half slowing down): a calibration's sequence of base poses.
         const std::vector<double> roll = p.numbers("roll", {0, 15, -15, 0, 0, 10});
         const std::vector<double> pitch = p.numbers("pitch", {0, 0, 0, 15, -15, -20});
         if (roll.empty() || roll.size() != pitch.size())
           p.fail("pitch", std::to_string(pitch.size()) + " angles for " + std::to_string(roll.size()) + " roll angles");
         for (double a : roll)
           if (std::abs(a) > 90) p.fail("roll", "beyond 90 degrees");
         for (double a : pitch)
           if (std::abs(a) > 90) p.fail("pitch", "beyond 90 degrees");
         const double hold = p.positive("hold", 20.0), move = p.positive("move", 2.0);
         const auto steps = [&](const std::vector<double>& angles) {
           std::vector<std::pair<double, double>> segments;
           for (std::size_t k = 0; k + 1 < angles.size(); ++k) {
             const double a = 4.0 * radians(angles[k + 1] - angles[k]) / (move * move);
             segments.insert(segments.end(), {{hold, 0.0}, {0.5 * move, a}, {0.5 * move, -a}});
           }
           return Signal::constant(radians(angles[0])) + Signal::accelerationSegments(segments);
         };
         BaseTrajectory m;
         m.rotations.push_back(stage(Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), steps(roll)));
         m.rotations.push_back(stage(Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero(), steps(pitch)));
         return m;
       }},
      {"ship",
       [](Parameters& p) {
         BaseTrajectory m;
         Signal roll, pitch;
         for (const auto& [amp, freq] : p.sines("roll", "roll_freq", {5.0}, {0.1})) roll += Signal::sinusoid(radians(amp), freq);
         for (const auto& [amp, freq] : p.sines("pitch", "pitch_freq", {2.0}, {0.15})) pitch += Signal::sinusoid(radians(amp), freq, 0.7);
         for (const auto& [amp, freq] : p.sines("heave", "heave_freq", {1.0}, {0.08})) m.translation[2] += Signal::sinusoid(amp, freq, 1.3);
         m.rotations.push_back(stage(Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), roll));
         m.rotations.push_back(stage(Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero(), pitch));
         return m;
       }},
  };
  return table;
}

// Splits "name:k=v,k=[a,b,c] k=v" into the name and its pairs.
std::pair<std::string, std::map<std::string, std::string>> tokenize(const std::string& spec) {
  std::vector<std::string> words;
  std::string current;
  int depth = 0;
  for (char c : spec) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    const bool separator = depth == 0 && (c == ' ' || c == '\t' || c == ',' || (c == ':' && words.empty()));
    if (separator) {
      if (!current.empty()) words.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) words.push_back(current);
  if (depth != 0) throw MotionError("motion spec '" + spec + "' has unbalanced brackets");
  if (words.empty()) throw MotionError("empty motion spec");
  std::map<std::string, std::string> values;
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::size_t equals = words[i].find('=');
    if (equals == std::string::npos || equals == 0)
      throw MotionError("motion '" + words[0] + "': '" + words[i] + "' is not key=value");
    const std::string key = words[i].substr(0, equals);
    if (values.count(key)) throw MotionError("motion '" + words[0] + "': parameter " + key + " given twice");
    values[key] = words[i].substr(equals + 1);
  }
  return {words[0], values};
}

}  // namespace

bool BaseTrajectory::rotates() const {
  for (const RotationStage& s : rotations)
    if (!s.angle.isZero()) return true;
  return false;
}

bool BaseTrajectory::turns() const {
  for (const RotationStage& s : rotations)
    if (!s.angle.isConstant()) return true;
  return false;
}

BaseTrajectory& BaseTrajectory::operator+=(const BaseTrajectory& other) {
  for (int k = 0; k < 3; ++k) translation[k] += other.translation[k];
  rotations.insert(rotations.end(), other.rotations.begin(), other.rotations.end());
  description += (description.empty() || other.description.empty() ? "" : " + ") + other.description;
  return *this;
}

std::vector<std::string> motionNames() {
  std::vector<std::string> names;
  for (const auto& [name, builder] : builders()) names.push_back(name);
  return names;
}

BaseTrajectory parseMotion(const std::string& spec) {
  auto [name, values] = tokenize(spec);
  const auto it = builders().find(name);
  if (it == builders().end()) {
    std::string known;
    for (const std::string& n : motionNames()) known += (known.empty() ? "" : ", ") + n;
    throw MotionError("unknown motion '" + name + "' (known: " + known + ")");
  }
  Parameters parameters(name, values);
  BaseTrajectory motion = it->second(parameters);
  parameters.checkAllUsed();
  motion.description = spec;
  return motion;
}

BaseTrajectory parseMotions(const std::vector<std::string>& specs) {
  BaseTrajectory total;
  for (const std::string& spec : specs) total += parseMotion(spec);
  return total;
}

BaseTrajectory loadScenario(const std::string& path) {
  std::istringstream file;
  try {
    file.str(readTextFile(path, kMaxScenarioBytes, "scenario file"));
  } catch (const Error& e) {  // the core's plain Error, as this layer's type
    throw MotionError(e.what());
  }
  std::vector<std::string> specs;
  std::string line;
  while (std::getline(file, line)) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    specs.push_back(line.substr(first));
  }
  if (specs.empty()) throw MotionError("scenario file '" + path + "' holds no motion");
  try {
    return parseMotions(specs);
  } catch (const MotionError& e) {
    throw MotionError("scenario file '" + path + "': " + e.what());
  }
}

}  // namespace gravcomp::simbody

// A hold is a stretch of joint states in which every joint is still (and the base's gyro, when
// there is one, reads no turning). Its first `settle` seconds are dropped (the arm settling) and
// its last `trim_end` seconds (a move starts before the joints are fast enough to end the
// stretch); at least min_duration must remain. That is averaged: positions, the torques the
// actuators applied (the joint state's torque field, which stays honest when something else pushes
// the arm), and the accelerometer readings stamped inside it.

#include "holds.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "channels.hpp"
#include "gravcomp/text.hpp"
#include "log_reader.hpp"
#include "messages.hpp"

namespace gravcomp::logtools {
namespace {

namespace ch = gravcomp::channels;

// Names from a log and arguments, shown escaped and cut (text.hpp) so that a message stays on one line.
std::string escaped(const std::string& text) { return printable(text, 200); }

// Seconds and speeds: non-negative, and at most a million (a stretch of eleven days).
double positiveNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0 || v > 1e6)
    throw std::invalid_argument("holds: --" + option + " takes a number from 0 to 1e6, got '" + escaped(text) + "'");
  return v;
}

// A joint name that can head a CSV column: not empty, no comma, quote or control character.
bool usableName(const std::string& name) {
  if (name.empty()) return false;
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f || c == ',' || c == '"') return false;
  return true;
}

// A still stretch being collected: its joint states, kept until it ends.
struct Stretch {
  std::int64_t run_id = 0, first_utime = 0, last_utime = 0;
  std::vector<std::int64_t> utimes;
  std::vector<Eigen::VectorXd> q, tau;
  bool open = false;
};

}  // namespace

HoldOptions parseHoldOptions(const std::vector<std::string>& args, std::string& log_path) {
  HoldOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      if (!log_path.empty()) throw std::invalid_argument("holds: one LOGFILE, got '" + escaped(log_path) + "' and '" + escaped(a) + "'");
      log_path = a;
      continue;
    }
    if (i + 1 >= args.size()) throw std::invalid_argument("holds: " + escaped(a) + " needs a value");
    const std::string value = args[++i];
    if (a == "--max-velocity") o.max_velocity = positiveNumber("max-velocity", value);
    else if (a == "--max-rate") o.max_rate = positiveNumber("max-rate", value);
    else if (a == "--min-duration") o.min_duration = positiveNumber("min-duration", value);
    else if (a == "--settle") o.settle = positiveNumber("settle", value);
    else if (a == "--trim-end") o.trim_end = positiveNumber("trim-end", value);
    else if (a == "--torque") {
      if (value != "state" && value != "command") throw std::invalid_argument("holds: --torque takes state or command, got '" + escaped(value) + "'");
      o.command_torque = value == "command";
    }
    else if (a == "--joint-names") {
      std::size_t start = 0;
      while (start <= value.size()) {
        const std::size_t comma = std::min(value.find(',', start), value.size());
        o.joint_names.push_back(value.substr(start, comma - start));
        if (o.joint_names.back().empty()) throw std::invalid_argument("holds: --joint-names has an empty name");
        start = comma + 1;
      }
    } else {
      throw std::invalid_argument("holds: unknown option " + escaped(a));
    }
  }
  if (log_path.empty()) throw std::invalid_argument("holds: give the LOGFILE");
  return o;
}

int extractHolds(const std::string& log_path, const HoldOptions& options, std::FILE* out, std::FILE* err) {
  LogReader reader(log_path);
  if (!reader.ok()) {
    std::fprintf(err, "gravcomp-log: cannot open the log %s\n", escaped(log_path).c_str());
    return 2;
  }
  std::vector<std::string> names = options.joint_names, problems;
  std::string truncated;
  std::vector<std::string> rows;
  int joints = -1;
  long malformed = 0, states = 0;
  bool have_gyro = false;
  double gyro_rate = 0.0;
  std::int64_t last_gyro_utime = 0;
  Stretch stretch;
  // Accelerometer readings (and commands, by the stamp of the state they answer) wait here until
  // the stretch they fall in is known.
  std::vector<std::pair<std::int64_t, Eigen::Vector3d>> readings;
  std::vector<std::pair<std::int64_t, Eigen::VectorXd>> commands;

  const auto close = [&]() {
    if (!stretch.open) return;
    stretch.open = false;
    // The first `settle` s are dropped (the arm still settling), and the last `trim_end` s (a move
    // begins before the joints are fast enough to end the stretch).
    const std::int64_t from = stretch.first_utime + static_cast<std::int64_t>(options.settle * 1e6);
    const std::int64_t to = stretch.last_utime - static_cast<std::int64_t>(options.trim_end * 1e6);
    if ((to - from) * 1e-6 < options.min_duration) return;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(joints), tau = Eigen::VectorXd::Zero(joints);
    int samples = 0;
    for (std::size_t k = 0; k < stretch.utimes.size(); ++k)
      if (stretch.utimes[k] >= from && stretch.utimes[k] <= to) {
        q += stretch.q[k];
        tau += stretch.tau[k];
        ++samples;
      }
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    int count = 0;
    for (const auto& [utime, reading] : readings)
      if (utime >= from && utime <= to) {
        f += reading;
        ++count;
      }
    if (count == 0 || samples == 0) {
      std::fprintf(err, "gravcomp-log: a still stretch at %.3f s has no accelerometer reading; left out\n", from * 1e-6);
      return;
    }
    q /= samples;
    tau /= samples;
    if (options.command_torque) {  // the commands that answered the states of the stretch instead
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(joints);
      int answered = 0;
      for (const auto& [state_utime, command] : commands)
        if (state_utime >= from && state_utime <= to && command.size() == joints) {
          sum += command;
          ++answered;
        }
      if (answered == 0) {
        std::fprintf(err, "gravcomp-log: a still stretch at %.3f s has no command on %s; left out\n", from * 1e-6, ch::GRAVCOMP_COMMAND);
        return;
      }
      tau = sum / answered;
    }
    f /= count;
    std::string row;
    char number[40];
    for (int i = 0; i < joints; ++i) {
      std::snprintf(number, sizeof number, "%s%.17g", i == 0 ? "" : ",", q[i]);
      row += number;
    }
    for (int i = 0; i < joints; ++i) {
      std::snprintf(number, sizeof number, ",%.17g", tau[i]);
      row += number;
    }
    for (int a = 0; a < 3; ++a) {
      std::snprintf(number, sizeof number, ",%.17g", f[a]);
      row += number;
    }
    char tail[720];
    std::snprintf(tail, sizeof tail, ",%.6f,%.6f,%d,%d", from * 1e-6, to * 1e-6, samples, count);
    rows.push_back(row + tail);
  };

  LogReader::Event ev;
  while (reader.next(ev, problems, truncated)) {
    const std::string channel = ev.e->channel;
    if (channel == ch::GRAVCOMP_DESCRIPTION && options.joint_names.empty()) {
      gravcomp_lcm::lcmt_robot_description m;
      if (!decodeExactly(m, ev.e->data, ev.e->datalen).empty()) { ++malformed; continue; }
      if (names.empty()) names = m.joint_names;
    } else if (channel == ch::GRAVCOMP_GYRO) {
      gravcomp_lcm::lcmt_gyro m;
      if (!decodeExactly(m, ev.e->data, ev.e->datalen).empty()) { ++malformed; continue; }
      const Eigen::Vector3d w(m.angular_velocity[0], m.angular_velocity[1], m.angular_velocity[2]);
      if (!w.allFinite()) { ++malformed; continue; }
      have_gyro = true;
      gyro_rate = w.norm();
      last_gyro_utime = m.utime;
    } else if (channel == ch::GRAVCOMP_COMMAND && options.command_torque) {
      gravcomp_lcm::lcmt_torque_command m;
      if (!decodeExactly(m, ev.e->data, ev.e->datalen).empty() || m.num_joints < 1 || m.num_joints > MAX_JOINTS) { ++malformed; continue; }
      const Eigen::Map<const Eigen::VectorXd> torque(m.torque, m.num_joints);
      if (!torque.allFinite()) { ++malformed; continue; }
      commands.emplace_back(m.state_utime, torque);
    } else if (channel == ch::GRAVCOMP_ACCEL) {
      gravcomp_lcm::lcmt_accelerometer m;
      if (!decodeExactly(m, ev.e->data, ev.e->datalen).empty()) { ++malformed; continue; }
      const Eigen::Vector3d f(m.specific_force[0], m.specific_force[1], m.specific_force[2]);
      if (!f.allFinite()) { ++malformed; continue; }
      readings.emplace_back(m.utime, f);
    } else if (channel == ch::GRAVCOMP_JOINT_STATE) {
      gravcomp_lcm::lcmt_joint_state m;
      if (!decodeExactly(m, ev.e->data, ev.e->datalen).empty() || m.num_joints < 1 || m.num_joints > MAX_JOINTS) { ++malformed; continue; }
      if (joints < 0) joints = m.num_joints;
      const Eigen::Map<const Eigen::VectorXd> q(m.position, m.num_joints), v(m.velocity, m.num_joints), tau(m.torque, m.num_joints);
      if (m.num_joints != joints || !q.allFinite() || !v.allFinite() || !tau.allFinite()) { ++malformed; continue; }
      ++states;
      const bool gyro_quiet = !have_gyro || (gyro_rate < options.max_rate && std::abs(m.utime - last_gyro_utime) < 100000);
      const bool still = v.cwiseAbs().maxCoeff() < options.max_velocity && gyro_quiet;
      const bool continues = stretch.open && m.run_id == stretch.run_id && m.utime > stretch.last_utime &&
                             m.utime - stretch.last_utime < 100000;  // a gap of 0.1 s ends a stretch
      if (!still || !continues) close();
      if (!still) continue;
      if (!stretch.open) {
        stretch = Stretch{};
        stretch.open = true;
        stretch.run_id = m.run_id;
        stretch.first_utime = m.utime;
      }
      stretch.last_utime = m.utime;
      stretch.utimes.push_back(m.utime);
      stretch.q.push_back(q);
      stretch.tau.push_back(tau);
      // Readings older than the stretch are no longer needed.
      if (readings.size() > 4096 && readings.front().first < stretch.first_utime - 1000000) {
        std::vector<std::pair<std::int64_t, Eigen::Vector3d>> recent;
        for (const auto& r : readings)
          if (r.first >= stretch.first_utime - 1000000) recent.push_back(r);
        readings.swap(recent);
      }
      if (commands.size() > 65536 && commands.front().first < stretch.first_utime - 1000000) {
        std::vector<std::pair<std::int64_t, Eigen::VectorXd>> recent;
        for (const auto& c : commands)
          if (c.first >= stretch.first_utime - 1000000) recent.push_back(c);
        commands.swap(recent);
      }
    }
  }
  close();
  malformed += static_cast<long>(problems.size());
  if (joints < 0) {
    std::fprintf(err, "gravcomp-log: %s has no joint state on %s\n", escaped(log_path).c_str(), ch::GRAVCOMP_JOINT_STATE);
    return 2;
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (!usableName(names[k])) {
      std::fprintf(err, "gravcomp-log: joint name '%s' cannot head a CSV column (empty, or a comma, quote or control character); give --joint-names\n",
                   escaped(names[k]).c_str());
      return 2;
    }
    for (std::size_t j = 0; j < k; ++j)
      if (names[j] == names[k]) {
        std::fprintf(err, "gravcomp-log: joint name '%s' appears twice; give --joint-names\n", escaped(names[k]).c_str());
        return 2;
      }
  }
  if (static_cast<int>(names.size()) != joints) {
    std::fprintf(err, "gravcomp-log: %s", names.empty() ? "the log has no robot description (GRAVCOMP_DESCRIPTION); give --joint-names a,b,...\n"
                                                          : "the joint names do not match the joint states' joint count\n");
    return 2;
  }
  std::string header;
  for (const std::string& n : names) header += (header.empty() ? "q_" : ",q_") + n;
  for (const std::string& n : names) header += ",tau_" + n;
  std::fprintf(out, "%s,f_x,f_y,f_z,t_start,t_end,states,readings\n", header.c_str());
  for (const std::string& row : rows) std::fprintf(out, "%s\n", row.c_str());
  char gyro[64] = "";
  if (have_gyro) std::snprintf(gyro, sizeof gyro, ", the gyro below %g rad/s", options.max_rate);
  std::fprintf(err,
               "gravcomp-log: %zu holds from %ld joint states (every joint below %g rad/s or m/s%s; %g s kept of each still stretch "
               "after dropping its first %g s and last %g s)\n",
               rows.size(), states, options.max_velocity, gyro, options.min_duration, options.settle, options.trim_end);
  if (malformed > 0) std::fprintf(err, "gravcomp-log: %ld malformed events were left out\n", malformed);
  return rows.empty() || malformed > 0 ? 1 : 0;
}

}  // namespace gravcomp::logtools

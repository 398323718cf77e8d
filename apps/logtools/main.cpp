// gravcomp-log: checks LCM event logs of the gravcomp apps and turns them into CSV files.
//
//   gravcomp-log check LOGFILE        decode every event with its channel's type; exit 1 if any is
//                                     malformed (or the file is not a clean sequence of events)
//   gravcomp-log csv LOGFILE OUTDIR   OUTDIR/<CHANNEL>.csv for each known channel (header row;
//                                     t = seconds since the log's first event)
//   gravcomp-log holds LOGFILE [--max-velocity V] [--max-rate W] [--min-duration S] [--settle S]
//                     [--trim-end S] [--joint-names a,b,...] [--torque state|command]   the static holds, as gravcomp-identify's holds file, on stdout
//
// Exit status: 0 fine, 1 malformed events (csv: skipped ones; the files are still written),
// 2 bad arguments or an unreadable file.
#include "holds.hpp"
#include "log_reader.hpp"
#include "messages.hpp"

#include "channels.hpp"
#include "command_line.hpp"

#include <lcm/eventlog.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace gravcomp::logtools;
namespace ch = gravcomp::channels;

// ---- visitors --------------------------------------------------------------------------------------

struct CheckVisitor {
  std::string problem;
  int numJoints = 0;

  void fail(const std::string& why) {
    if (problem.empty()) problem = why;
  }
  void finite(const std::string& name, double x) {
    if (!std::isfinite(x)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%g", x);
      fail(name + " is " + buf);
    }
  }
  void integer(const char*, std::int64_t) {}
  void count(const char* name, std::int32_t n) {
    if (n < 0 || n > MAX_JOINTS)
      fail(std::string(name) + " = " + std::to_string(n) + " is outside 0.." + std::to_string(MAX_JOINTS));
    else
      numJoints = n;
  }
  void real(const char* name, double x) { finite(name, x); }
  void vec(const char* name, const double* v, int n, const char* const* suffix) {
    for (int i = 0; i < n; ++i) finite(std::string(name) + "_" + suffix[i], v[i]);
  }
  void joints(const char* name, const double* v, std::int32_t n) {
    const int used = std::clamp<std::int32_t>(n, 0, MAX_JOINTS);
    for (int i = 0; i < used; ++i) finite(std::string(name) + "_" + std::to_string(i), v[i]);
  }
  void text(const char*, const std::string&) {}
  void texts(const char*, const std::vector<std::string>&) {}
};

// The widest joint array over a channel decides its CSV columns.
struct HeaderVisitor {
  std::ostream& out;
  int maxJoints;
  void col(const std::string& name) { out << ',' << name; }
  void integer(const char* name, std::int64_t) { col(name); }
  void count(const char* name, std::int32_t) { col(name); }
  void real(const char* name, double) { col(name); }
  void vec(const char* name, const double*, int n, const char* const* suffix) {
    for (int i = 0; i < n; ++i) col(std::string(name) + "_" + suffix[i]);
  }
  void joints(const char* name, const double*, std::int32_t) {
    for (int i = 0; i < maxJoints; ++i) col(std::string(name) + "_" + std::to_string(i));
  }
  void text(const char* name, const std::string&) { col(name); }
  void texts(const char* name, const std::vector<std::string>&) {
    for (int i = 0; i < maxJoints; ++i) col(std::string(name) + "_" + std::to_string(i));
  }
};

struct RowVisitor {
  std::ostream& out;
  int maxJoints;
  void number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    out << ',' << buf;
  }
  void quoted(const std::string& s) {
    out << ",\"";
    for (char c : s) {
      if (c == '"') out << '"';
      out << c;
    }
    out << '"';
  }
  void integer(const char*, std::int64_t v) { out << ',' << v; }
  void count(const char*, std::int32_t v) { out << ',' << v; }
  void real(const char*, double x) { number(x); }
  void vec(const char*, const double* v, int n, const char* const*) {
    for (int i = 0; i < n; ++i) number(v[i]);
  }
  void joints(const char*, const double* v, std::int32_t n) {
    for (int i = 0; i < maxJoints; ++i) {
      if (i < n)
        number(v[i]);
      else
        out << ',';
    }
  }
  void text(const char*, const std::string& s) { quoted(s); }
  void texts(const char*, const std::vector<std::string>& v) {
    for (int i = 0; i < maxJoints; ++i) {
      if (i < static_cast<int>(v.size()))
        quoted(v[static_cast<std::size_t>(i)]);
      else
        out << ',';
    }
  }
};

// ---- channels ----------------------------------------------------------------------------------------

struct Channel {
  const char* name;
  explicit Channel(const char* n) : name(n) {}
  virtual ~Channel() = default;
  virtual const char* typeName() const = 0;
  // "" if the event decodes exactly and its contents are sane; numJoints is set then.
  virtual std::string check(const void* data, int size, int& numJoints) const = 0;
  virtual void header(std::ostream& out, int maxJoints) const = 0;
  virtual void row(std::ostream& out, const void* data, int size, int maxJoints) const = 0;
};

template <class T>
struct TypedChannel : Channel {
  using Channel::Channel;
  const char* typeName() const override { return T::getTypeName(); }
  std::string check(const void* data, int size, int& numJoints) const override {
    T m;
    std::string why;
    try {
      why = decodeExactly(m, data, size);
    } catch (const std::exception& e) {
      why = std::string("decoding threw: ") + e.what();
    }
    if (!why.empty()) return why;
    CheckVisitor v;
    visit(m, v);
    numJoints = v.numJoints;
    return v.problem;
  }
  void header(std::ostream& out, int maxJoints) const override {
    T m{};
    HeaderVisitor v{out, maxJoints};
    out << 't';
    visit(m, v);
    out << '\n';
  }
  void row(std::ostream& out, const void* data, int size, int maxJoints) const override {
    T m;
    if (!decodeExactly(m, data, size).empty()) return;
    RowVisitor v{out, maxJoints};
    visit(m, v);
  }
};

std::vector<std::unique_ptr<Channel>> makeChannels() {
  std::vector<std::unique_ptr<Channel>> c;
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_joint_state>>(ch::GRAVCOMP_JOINT_STATE));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_accelerometer>>(ch::GRAVCOMP_ACCEL));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_gyro>>(ch::GRAVCOMP_GYRO));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_torque_command>>(ch::GRAVCOMP_COMMAND));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_controller_status>>(ch::GRAVCOMP_STATUS));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_plant_truth>>(ch::GRAVCOMP_TRUTH));
  c.push_back(std::make_unique<TypedChannel<gravcomp_lcm::lcmt_robot_description>>(ch::GRAVCOMP_DESCRIPTION));
  return c;
}

// ---- the two modes -------------------------------------------------------------------------------------

struct ChannelStats {
  std::int64_t events = 0;
  std::int64_t malformed = 0;
  int maxJoints = 0;
};

struct Scan {
  std::vector<std::unique_ptr<Channel>> channels = makeChannels();
  std::vector<ChannelStats> stats = std::vector<ChannelStats>(channels.size());
  std::map<std::string, std::int64_t> unknown;
  std::vector<std::string> problems;
  std::string truncated_end;  // a partial last event: a warning, not a problem
  std::int64_t events = 0;
  std::int64_t malformed = 0;  // events plus framing problems
  std::int64_t firstTimestamp = 0;

  int find(const char* channel) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (std::strcmp(channels[i]->name, channel) == 0) return static_cast<int>(i);
    return -1;
  }
};

bool scan(const std::string& path, Scan& s) {
  LogReader reader(path);
  if (!reader.ok()) return false;
  LogReader::Event ev;
  while (reader.next(ev, s.problems, s.truncated_end)) {
    if (s.events == 0) s.firstTimestamp = ev.e->timestamp;
    ++s.events;
    const int k = s.find(ev.e->channel);
    if (k < 0) {
      ++s.unknown[ev.e->channel];
      continue;
    }
    ChannelStats& st = s.stats[static_cast<std::size_t>(k)];
    ++st.events;
    int joints = 0;
    const std::string why = s.channels[static_cast<std::size_t>(k)]->check(ev.e->data, ev.e->datalen, joints);
    if (!why.empty()) {
      ++st.malformed;
      s.problems.push_back("event " + std::to_string(ev.e->eventnum) + " on " + ev.e->channel + ": " + why);
    } else {
      st.maxJoints = std::max(st.maxJoints, joints);
    }
  }
  s.malformed = static_cast<std::int64_t>(s.problems.size());
  return true;
}

void printProblems(const Scan& s, std::FILE* out) {
  const std::size_t shown = std::min<std::size_t>(s.problems.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) std::fprintf(out, "  %s\n", s.problems[i].c_str());
  if (s.problems.size() > shown) std::fprintf(out, "  ... and %zu more\n", s.problems.size() - shown);
}

int check(const std::string& path) {
  Scan s;
  if (!scan(path, s)) {
    std::fprintf(stderr, "gravcomp-log: cannot open the log %s: %s\n", path.c_str(), std::strerror(errno));
    return 2;
  }
  std::printf("%s: %lld events\n", path.c_str(), static_cast<long long>(s.events));
  std::printf("  %-22s %-24s %8s %10s\n", "channel", "type", "events", "malformed");
  for (std::size_t i = 0; i < s.channels.size(); ++i)
    std::printf("  %-22s %-24s %8lld %10lld\n", s.channels[i]->name, s.channels[i]->typeName(),
                static_cast<long long>(s.stats[i].events), static_cast<long long>(s.stats[i].malformed));
  for (const auto& [name, n] : s.unknown)
    std::printf("  %-22s %-24s %8lld\n", name.c_str(), "(unknown channel)", static_cast<long long>(n));
  if (!s.truncated_end.empty())
    std::printf("WARNING: the log ends in a partial event (%s), as a logger stopped mid-write leaves it; "
                "ignored\n", s.truncated_end.c_str());
  if (s.malformed == 0) {
    std::printf("OK: every event on a known channel decodes exactly and is sane\n");
    return 0;
  }
  std::printf("MALFORMED: %lld problem(s)\n", static_cast<long long>(s.malformed));
  printProblems(s, stdout);
  return 1;
}

int csv(const std::string& path, const std::string& outDir) {
  Scan s;
  if (!scan(path, s)) {
    std::fprintf(stderr, "gravcomp-log: cannot open the log %s: %s\n", path.c_str(), std::strerror(errno));
    return 2;
  }
  struct stat st {};
  if (stat(outDir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    if (mkdir(outDir.c_str(), 0777) != 0) {
      std::fprintf(stderr, "gravcomp-log: cannot create the directory %s: %s\n", outDir.c_str(), std::strerror(errno));
      return 2;
    }
  }
  std::vector<std::ofstream> files(s.channels.size());
  std::vector<std::int64_t> rows(s.channels.size(), 0);
  for (std::size_t i = 0; i < s.channels.size(); ++i) {
    const std::string file = outDir + "/" + s.channels[i]->name + ".csv";
    files[i].open(file);
    if (!files[i]) {
      std::fprintf(stderr, "gravcomp-log: cannot write %s\n", file.c_str());
      return 2;
    }
    s.channels[i]->header(files[i], s.stats[i].maxJoints);
  }
  LogReader reader(path);
  LogReader::Event ev;
  std::vector<std::string> ignored;  // reported by the scan already
  std::string ignored_end;
  while (reader.ok() && reader.next(ev, ignored, ignored_end)) {
    const int k = s.find(ev.e->channel);
    if (k < 0) continue;
    const auto i = static_cast<std::size_t>(k);
    int joints = 0;
    if (!s.channels[i]->check(ev.e->data, ev.e->datalen, joints).empty()) continue;
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", static_cast<double>(ev.e->timestamp - s.firstTimestamp) * 1e-6);
    files[i] << t;
    s.channels[i]->row(files[i], ev.e->data, ev.e->datalen, s.stats[i].maxJoints);
    files[i] << '\n';
    ++rows[i];
  }
  for (std::size_t i = 0; i < s.channels.size(); ++i) {
    files[i].close();
    std::printf("%s/%s.csv: %lld rows\n", outDir.c_str(), s.channels[i]->name, static_cast<long long>(rows[i]));
  }
  for (const auto& [name, n] : s.unknown)
    std::printf("skipped %lld events on the unknown channel %s\n", static_cast<long long>(n), name.c_str());
  if (s.malformed == 0) return 0;
  std::fprintf(stderr, "gravcomp-log: %lld problem(s) in %s; malformed events were left out:\n",
               static_cast<long long>(s.malformed), path.c_str());
  printProblems(s, stderr);
  return 1;
}

int usage(std::FILE* out, int status) {
  std::fprintf(out,
               "usage: gravcomp-log check LOGFILE\n"
               "       gravcomp-log csv LOGFILE OUTDIR\n"
               "       gravcomp-log holds LOGFILE [--max-velocity V] [--max-rate W] [--min-duration S] [--settle S]\n"
               "                         [--trim-end S] [--joint-names a,b,...] [--torque state|command] > holds.csv\n"
               "check: decode every event of an LCM log with its channel's gravcomp_lcm type; exit 1 if\n"
               "       any is malformed. csv: one OUTDIR/<CHANNEL>.csv per known channel.\n"
               "holds: the static holds (every joint slower than --max-velocity, default 0.01 rad/s or m/s, and\n"
               "       the gyro, when logged, below --max-rate, default 0.005 rad/s; of each still stretch the first\n"
               "       --settle, default 0.5 s, and the last --trim-end, default 0.1 s, dropped, and at least\n"
               "       --min-duration, default 0.5 s, left): mean joint positions, actuator torques (the joint\n"
               "       state's torque, or with --torque command the commands that answered those states) and\n"
               "       accelerometer reading of each, as gravcomp-identify reads them.\n");
  return status;
}

// The subcommands; an exception leaves as one line and exit 2 (cli::runReportingErrors).
int run(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) return usage(stdout, 0);
  if (args.size() == 2 && args[0] == "check") return check(args[1]);
  if (args.size() == 3 && args[0] == "csv") return csv(args[1], args[2]);
  if (!args.empty() && args[0] == "holds") {
    std::string log;
    const HoldOptions options = parseHoldOptions(std::vector<std::string>(args.begin() + 1, args.end()), log);
    return extractHolds(log, options, stdout, stderr);
  }
  return usage(stderr, 2);
}

}  // namespace

int main(int argc, char** argv) { return gravcomp::cli::runReportingErrors("gravcomp-log", &run, argc, argv); }

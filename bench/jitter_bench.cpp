// Real-time hygiene: the plant's tick-to-tick jitter and its missed deadlines (ticks whose
// command did not arrive in time) in a real-time run of the hub, the controller and the plant,
// with and without --rt on both apps, with and without a CPU hog (one busy process per CPU). Each
// case is one 3 s run; the report shows the percentiles the plant prints.
#include <unistd.h>

#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "process.hpp"

namespace {
using gravcomp::testing::Child;

struct Jitter {
  double p50 = -1, p99 = -1, p999 = -1, max = -1;
  long ticks = 0, missed = 0, late = 0;
  std::string error;
};

Jitter run(bool realtime, bool hog) {
  Jitter j;
  std::vector<std::unique_ptr<Child>> hogs;
  if (hog)
    for (long cpu = 0; cpu < sysconf(_SC_NPROCESSORS_ONLN); ++cpu)
      hogs.push_back(std::make_unique<Child>(std::vector<std::string>{"/bin/sh", "-c", "while :; do :; done"}, Child::DevNull));
  Child hub({GRAVCOMP_HUB_EXE, "--port", "0"});
  const auto line = hub.readLine(5000);
  std::smatch m;
  if (!line || !std::regex_search(*line, m, std::regex(R"(127\.0\.0\.1:(\d+))"))) {
    j.error = "no hub";
    return j;
  }
  const std::string url = "tcpq://127.0.0.1:" + std::string(m[1]);
  std::vector<std::string> controller_args = {GRAVCOMP_CONTROLLER_EXE, "--lcm-url", url, "--mode", "pd+dg"};
  std::vector<std::string> plant_args = {GRAVCOMP_PLANT_EXE, "--lcm-url", url, "--duration", "3", "--motion", "rock axis=y min=0 max=10 freq=1"};
  if (realtime) {
    controller_args.insert(controller_args.end(), {"--rt", "--rt-cpu", "0"});
    plant_args.insert(plant_args.end(), {"--rt", "--rt-cpu", std::to_string(sysconf(_SC_NPROCESSORS_ONLN) > 1 ? 1 : 0)});
  }
  Child controller(controller_args, Child::Pipe, Child::DevNull);
  if (!controller.readLine(10000)) {
    j.error = "no controller";
    return j;
  }
  Child plant(plant_args, Child::Pipe, Child::Inherit);
  const std::string out = plant.readAll(60000);
  if (std::regex_search(out, m, std::regex(R"((\d+) ticks, \d+ commands \(\d+ rejected\), (\d+) ticks without a fresh command)"))) {
    j.ticks = std::stol(m[1]);
    j.missed = std::stol(m[2]);
  }
  if (std::regex_search(out, m, std::regex(R"(jitter p50 ([0-9.]+) us, p99 ([0-9.]+) us, p99.9 ([0-9.]+) us, max ([0-9.]+) us over \d+ intervals; (\d+))"))) {
    j.p50 = std::stod(m[1]);
    j.p99 = std::stod(m[2]);
    j.p999 = std::stod(m[3]);
    j.max = std::stod(m[4]);
    j.late = std::stol(m[5]);
  } else {
    j.error = "the plant printed no jitter line: " + out;
  }
  return j;
}

void jitter(benchmark::State& bench, bool realtime, bool hog) {
  Jitter j;
  for (auto _ : bench) {
    j = run(realtime, hog);
    bench.SetIterationTime(3.0);
  }
  if (!j.error.empty()) {
    bench.SkipWithError(j.error.c_str());
    return;
  }
  bench.counters["p50_us"] = j.p50;
  bench.counters["p99_us"] = j.p99;
  bench.counters["p999_us"] = j.p999;
  bench.counters["max_us"] = j.max;
  bench.counters["ticks"] = static_cast<double>(j.ticks);
  bench.counters["missed"] = static_cast<double>(j.missed);
  bench.counters["late"] = static_cast<double>(j.late);
}
}  // namespace

BENCHMARK_CAPTURE(jitter, plain_idle, false, false)->Name("jitter/plain/idle")->Iterations(1)->Repetitions(1)->UseManualTime();
BENCHMARK_CAPTURE(jitter, rt_idle, true, false)->Name("jitter/rt/idle")->Iterations(1)->Repetitions(1)->UseManualTime();
BENCHMARK_CAPTURE(jitter, plain_hog, false, true)->Name("jitter/plain/hog")->Iterations(1)->Repetitions(1)->UseManualTime();
BENCHMARK_CAPTURE(jitter, rt_hog, true, true)->Name("jitter/rt/hog")->Iterations(1)->Repetitions(1)->UseManualTime();

BENCHMARK_MAIN();

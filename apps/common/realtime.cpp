#include "realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace gravcomp::cli {

RealtimeRequest realtimeRequest(const CommandLine& options) {
  RealtimeRequest r;
  r.enabled = options.count("rt") > 0;
  const double priority = numberOption(options, "rt-priority", 80.0, true);
  if (priority != std::floor(priority) || priority < 1 || priority > 99) throw UsageError("--rt-priority must be a whole number from 1 to 99");
  r.priority = static_cast<int>(priority);
  if (options.count("rt-cpu")) {
    const double cpu = numberOption(options, "rt-cpu", 0.0, false);
    if (cpu != std::floor(cpu) || cpu < 0 || cpu >= CPU_SETSIZE) throw UsageError("--rt-cpu must be a CPU number");
    r.cpu = static_cast<int>(cpu);
  }
  if (!r.enabled && (options.count("rt-priority") || options.count("rt-cpu"))) throw UsageError("--rt-priority and --rt-cpu go with --rt");
  return r;
}

std::string enableRealtime(const RealtimeRequest& request) {
  if (!request.enabled) return "";
  std::string said;
  sched_param param{};
  param.sched_priority = request.priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0)
    said += "SCHED_FIFO priority " + std::to_string(request.priority) + "; ";
  else
    said += std::string("SCHED_FIFO not permitted (") + std::strerror(errno) + ": needs CAP_SYS_NICE or an rtprio limit); ";
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
    said += "memory locked; ";
  else
    said += std::string("memory not locked (") + std::strerror(errno) + ": needs CAP_IPC_LOCK or a memlock limit); ";
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(request.cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) == 0) said += "pinned to CPU " + std::to_string(request.cpu) + "; ";
    else said += "not pinned to CPU " + std::to_string(request.cpu) + " (" + std::strerror(errno) + "); ";
  }
  said.resize(said.size() - 2);
  return said;
}

}  // namespace gravcomp::cli

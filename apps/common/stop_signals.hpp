#pragma once
// SIGINT and SIGTERM for the apps, installed without SA_RESTART: a signal must end even a read
// blocked inside LCM (which reads a whole frame before it returns).
#include <csignal>

namespace gravcomp::cli {

inline void stopOnSignals(void (*handler)(int)) {
  struct sigaction stop_on {};
  stop_on.sa_handler = handler;
  sigemptyset(&stop_on.sa_mask);
  sigaction(SIGINT, &stop_on, nullptr);
  sigaction(SIGTERM, &stop_on, nullptr);
}

}  // namespace gravcomp::cli

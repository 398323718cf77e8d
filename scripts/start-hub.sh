#!/usr/bin/env bash
# Starts gravcomp-hub (build/bin/gravcomp-hub) in the background on 127.0.0.1:PORT, waits (at most
# 5 s) until it accepts connections and prints its PID on stdout.
#
#   pid=$(scripts/start-hub.sh 7700)      # LCM clients then use tcpq://127.0.0.1:7700
#   ...
#   kill "$pid"                            # SIGTERM (or SIGINT): clean shutdown
#
# Extra arguments go to the hub (e.g. --verbose). Its output goes to a log file named on stderr
# (GRAVCOMP_HUB_LOG overrides it); GRAVCOMP_HUB overrides the binary. Exit 1 if it does not come up.
set -euo pipefail
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
port=$1
shift
root=$(cd "$(dirname "$0")/.." && pwd)
hub=${GRAVCOMP_HUB:-$root/build/bin/gravcomp-hub}
if [ ! -x "$hub" ]; then
  echo "start-hub.sh: $hub not found: build the project first (cmake --build build)" >&2
  exit 1
fi
log=${GRAVCOMP_HUB_LOG:-$(mktemp "${TMPDIR:-/tmp}/gravcomp-hub-$port.XXXXXX")}
"$hub" --port "$port" "$@" >"$log" 2>&1 </dev/null &
pid=$!
for _ in $(seq 100); do
  if grep -q '^gravcomp-hub listening on ' "$log" 2>/dev/null; then
    echo "$(head -n1 "$log") (pid $pid, log $log)" >&2
    echo "$pid"
    exit 0
  fi
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "start-hub.sh: gravcomp-hub exited: $(cat "$log")" >&2
    exit 1
  fi
  sleep 0.05
done
kill "$pid" 2>/dev/null || true
echo "start-hub.sh: gravcomp-hub did not report listening within 5 s (log: $log)" >&2
exit 1

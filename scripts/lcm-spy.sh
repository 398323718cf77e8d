#!/usr/bin/env bash
# lcm-spy with the gravcomp message types, on the gravcomp hub at tcpq://127.0.0.1:${PORT:-7700}.
#
#   scripts/start-hub.sh 7700 && PORT=7700 scripts/lcm-spy.sh
#
# Debian's /usr/bin/lcm-spy does not start on Java 17 (it passes -Xincgc), so this runs the Spy class
# directly; it finds the types in build/lcmtypes/gravcomp_lcmtypes.jar (GRAVCOMP_LCMTYPES_JAR
# overrides it) on the class path. Extra arguments go to lcm-spy. Needs a display (X11).
#
# Recording on the same hub (note: lcm-logger's -l is broken in LCM 1.3.1, use --lcm-url=; -f only
# means "overwrite"):
#   lcm-logger --lcm-url=tcpq://127.0.0.1:7700 -f run.lcmlog     # Ctrl-C (SIGINT) to stop
#   build/bin/gravcomp-log check run.lcmlog
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
port=${PORT:-7700}
types=${GRAVCOMP_LCMTYPES_JAR:-$root/build/lcmtypes/gravcomp_lcmtypes.jar}
classpath=/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar:$types
for jar in ${classpath//:/ }; do
  if [ ! -f "$jar" ]; then
    echo "lcm-spy.sh: $jar not found (apt-get install liblcm-java libjchart2d-java; build the project for the types)" >&2
    exit 1
  fi
done
exec java -cp "$classpath" lcm.spy.Spy --lcm-url="tcpq://127.0.0.1:$port" "$@"

#!/usr/bin/env bash
# The benchmark job from a fresh clone: install what is missing, configure (Release, Ninja), build the
# benchmark programs and what they need, run them (10 repetitions each, randomly interleaved) and
# write + print the report, build/bench/results.md, with a Python section (the package against the C++
# calls and against Pinocchio's Python, pin from PyPI in build/bench-venv). About 4-5 minutes on 2 cores from scratch.
#
#   bash scripts/bench.sh                      # everything
#   GRAVCOMP_BENCH_MIN_TIME=0.2 bash scripts/bench.sh   # longer repetitions (default 0.05 s)
#   bash scripts/bench.sh --benchmark_filter=N:7       # extra flags go to the benchmark programs
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The Python package's module, for the report's Python section; Pinocchio from PyPI beside it.
python=$(bash scripts/python-env.sh build)
pinocchio=$(bash scripts/pinocchio-env.sh build) || pinocchio=""
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRAVCOMP_BUILD_BENCHMARKS=ON -DGRAVCOMP_BUILD_PYTHON=ON "-DPython_EXECUTABLE=$python"
# Only the benchmarks, the module and their dependencies (the test suite is not needed to time anything).
cmake --build build --parallel 2 --target bench/all _gravcomp
python3 bench/report.py --build-dir build --min-time "${GRAVCOMP_BENCH_MIN_TIME:-0.05}" --repetitions 10 \
  --python "$python" --pinocchio-python "$pinocchio" -- "$@"

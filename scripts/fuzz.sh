#!/usr/bin/env bash
# Runs every libFuzzer target of test/fuzz for SECONDS each (default 60), built with Debian's
# clang under AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/. The seed corpus in
# the repository is only read: new inputs go to build-fuzz/corpus. A crash is copied to
# test/fuzz/regressions/TARGET/ — commit it, and ctest replays it from then on — and the script
# fails.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
case "$seconds" in '' | *[!0-9]*) echo "usage: bash scripts/fuzz.sh [SECONDS]" >&2; exit 2 ;; esac
bash scripts/setup.sh
if ! command -v clang++-14 > /dev/null || ! ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a > /dev/null 2>&1; then
  sudo=$([ "$(id -u)" = 0 ] || echo sudo)
  $sudo apt-get install -y --no-install-recommends clang-14 libclang-rt-14-dev
fi
targets="urdf control hub motion"
mkdir -p build-fuzz
echo "building the fuzz targets with clang (build-fuzz/build.log)"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DGRAVCOMP_SANITIZE=ON -DGRAVCOMP_FUZZ=ON -DGRAVCOMP_BUILD_BENCHMARKS=OFF > build-fuzz/build.log
cmake --build build-fuzz --parallel 2 --target $(for t in $targets; do printf 'fuzz_%s ' "$t"; done) >> build-fuzz/build.log
status=0
for t in $targets; do
  work=build-fuzz/corpus/$t artifacts=build-fuzz/crashes/$t
  mkdir -p "$work" "$artifacts"
  echo "fuzz_$t: ${seconds} s"
  if ! ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$PWD/test/sanitizers/lsan.supp:print_suppressions=0 build-fuzz/fuzz-bin/fuzz_$t -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
       -artifact_prefix="$artifacts/" -print_final_stats=1 "$work" test/fuzz/corpus/$t 2> "build-fuzz/fuzz_$t.log"; then
    status=1
    for crash in "$artifacts"/*; do
      [ -f "$crash" ] || continue
      cp "$crash" "test/fuzz/regressions/$t/"
      echo "  crash: test/fuzz/regressions/$t/$(basename "$crash") (build-fuzz/fuzz_$t.log)"
    done
  fi
  grep -E "^stat::number_of_executed_units|^Done|ERROR" "build-fuzz/fuzz_$t.log" | sed 's/^/  /' || true
done
[ $status = 0 ] && echo "no crash in any target"
exit $status

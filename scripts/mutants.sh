#!/usr/bin/env bash
# Mutation testing by hand-picked mutants (scripts/mutants.txt): each one a bug a real change
# could bring into lib/core, lib/control or lib/identification. For each, one at a time, in a
# copy of the tree: apply it, rebuild incrementally, run the test programs it changed (each with
# --gtest_fail_fast and a timeout), put the file back. A mutant that no test notices SURVIVED:
# the suite is missing a test.
#   bash scripts/mutants.sh                 every mutant
#   bash scripts/mutants.sh --only NAME     some of them (comma-separated, repeatable, globs: 'ctrl-*')
#   bash scripts/mutants.sh --check         only check that every mutant still applies
#   bash scripts/mutants.sh --list          the mutants' names and what they stand for
# Options: --more (also the URDF layer's and the apps' tests that use the libraries), --jobs N
# (ninja's, 2), --workdir DIR (build-mutants/: the copy in src/, its build in
# build/, kept between runs so that the next run is incremental), --mutants FILE.
# Exit status: 0 every mutant killed, 1 some survived, 2 a setup error (a mutant that no longer
# applies, a tree that does not build or whose tests fail unmutated).
set -uo pipefail
shopt -u patsub_replacement 2>/dev/null || true  # bash 5.2: an & in a replacement is literal
# All of it in one function, read whole before it runs: editing this file during a run is safe.
main() {
cd "$(dirname "$0")/.."
root=$PWD
list=scripts/mutants.txt
workdir=$root/build-mutants
jobs=2
mode=run
more=false
patterns=()

die() { echo "mutants.sh: $*" >&2; exit 2; }
usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; }

while [ $# -gt 0 ]; do
  case "$1" in
    --only) [ $# -ge 2 ] || die "--only needs a name"; IFS=, read -r -a more <<<"$2"; patterns+=("${more[@]}"); shift 2 ;;
    --check) mode=check; shift ;;
    --more) more=true; shift ;;
    --list) mode=list; shift ;;
    --jobs) [ $# -ge 2 ] && [[ $2 =~ ^[1-9][0-9]*$ ]] || die "--jobs needs a positive number"; jobs=$2; shift 2 ;;
    --workdir) [ $# -ge 2 ] || die "--workdir needs a directory"; workdir=$(realpath -m "$2"); shift 2 ;;
    --mutants) [ $# -ge 2 ] || die "--mutants needs a file"; list=$2; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument '$1'" ;;
  esac
done
[ -f "$list" ] || die "no mutant list at $list"
case "$workdir" in "$root" | "$root/") die "the work directory cannot be the tree itself" ;; esac

# --- the list ----------------------------------------------------------------------------------
names=() files=() finds=() replaces=() whys=()
declare -A seen=()
errors=()
add_block() {  # the block read so far, if any
  [ -n "$b_name$b_file$b_find$b_why" ] || return 0
  local where="$list: block ending at line $line_no"
  [ -n "$b_name" ] || { errors+=("$where: no name"); return 0; }
  [ -z "${seen[$b_name]:-}" ] || errors+=("$where: the name '$b_name' is used twice")
  seen[$b_name]=1
  [ -n "$b_file" ] && [ -n "$b_find" ] && [ -n "$b_why" ] && $b_has_replace ||
    errors+=("$b_name: needs file, find, replace and why")
  names+=("$b_name") files+=("$b_file") finds+=("${b_find//\\n/$'\n'}") replaces+=("${b_replace//\\n/$'\n'}") whys+=("$b_why")
}
b_name='' b_file='' b_find='' b_replace='' b_why='' b_has_replace=false line_no=0
while IFS= read -r line || [ -n "$line" ]; do
  line_no=$((line_no + 1))
  line=${line%$'\r'}
  line=${line%"${line##*[![:space:]]}"}  # trailing whitespace
  if [ -z "$line" ]; then
    add_block
    b_name='' b_file='' b_find='' b_replace='' b_why='' b_has_replace=false
    continue
  fi
  [[ $line == '#'* ]] && continue
  key=${line%%:*} value=${line#*:}
  value=${value# }
  case "$key" in
    name) b_name=$value ;;
    file) b_file=$value ;;
    find) b_find=$value ;;
    replace) b_replace=$value; b_has_replace=true ;;
    why) b_why=$value ;;
    *) errors+=("$list:$line_no: unknown key '$key' (name, file, find, replace, why)") ;;
  esac
done <"$list"
add_block

# Every mutant must still apply to the tree as it is: its text exactly once in its file.
occurrences() {  # text needle -> 0, 1 or 2 (two or more)
  local text=$1 n=0
  while [ $n -lt 2 ] && [[ $text == *"$2"* ]]; do
    text=${text#*"$2"}
    n=$((n + 1))
  done
  echo "$n"
}
for k in "${!names[@]}"; do
  f=${files[$k]}
  if [ ! -f "$root/$f" ]; then
    errors+=("${names[$k]}: no file $f (moved? update the mutant)")
    continue
  fi
  IFS= read -r -d '' text <"$root/$f"
  case $(occurrences "$text" "${finds[$k]}") in
    0) errors+=("${names[$k]}: its text no longer occurs in $f (the code moved: update the mutant)") ;;
    2) errors+=("${names[$k]}: its text occurs more than once in $f (make it longer)") ;;
  esac
  [ "${finds[$k]}" != "${replaces[$k]}" ] || errors+=("${names[$k]}: the replacement equals the original")
done
if [ ${#errors[@]} -gt 0 ]; then
  printf 'mutants.sh: %s\n' "${errors[@]}" >&2
  exit 2
fi

# Which mutants to run.
chosen=()
for k in "${!names[@]}"; do
  if [ ${#patterns[@]} -eq 0 ]; then chosen+=("$k"); continue; fi
  for p in "${patterns[@]}"; do
    # shellcheck disable=SC2053  # a glob on purpose
    if [[ ${names[$k]} == $p ]]; then chosen+=("$k"); break; fi
  done
done
for p in "${patterns[@]}"; do
  matched=false
  for k in "${!names[@]}"; do [[ ${names[$k]} == $p ]] && matched=true; done
  $matched || die "no mutant is named '$p' (--list shows them)"
done

if [ "$mode" = list ]; then
  for k in "${chosen[@]}"; do printf '%-40s %-52s %s\n' "${names[$k]}" "${files[$k]}" "${whys[$k]}"; done
  exit 0
fi
if [ "$mode" = check ]; then
  echo "${#chosen[@]} mutants apply to the tree (each text found exactly once)"
  exit 0
fi

# --- the copy and its build --------------------------------------------------------------------
start_time=$SECONDS
src=$workdir/src
build=$workdir/build
logs=$workdir/logs
mkdir -p "$src" "$logs" || die "cannot create $workdir"
exec 9>"$workdir/lock"
if command -v flock >/dev/null; then flock -n 9 || die "another run is using $workdir"; fi

# The tree's files (tracked or new, not ignored; as they are in the working tree), copied where
# they differ from the copy's. Copies get a new time stamp, so that ninja rebuilds what they touch.
sync_tree() {
  local wanted=$workdir/files.wanted present=$workdir/files.present
  if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git -C "$root" ls-files --cached --others --exclude-standard
  else
    (cd "$root" && find . -type f -not -path './build*' -not -path './install*' -not -path './.git/*' | sed 's|^\./||')
  fi | while IFS= read -r f; do [ -f "$root/$f" ] && echo "$f"; done | LC_ALL=C sort >"$wanted"
  while IFS= read -r f; do
    if ! cmp -s "$root/$f" "$src/$f"; then
      mkdir -p "$src/$(dirname "$f")" && cp "$root/$f" "$src/$f" || return 1
    fi
  done <"$wanted"
  (cd "$src" && find . -type f | sed 's|^\./||' | LC_ALL=C sort) >"$present"
  LC_ALL=C comm -13 "$wanted" "$present" | while IFS= read -r f; do rm -f "$src/$f"; done
}
sync_tree || die "cannot copy the tree to $src"

# The programs that test the three libraries (Eigen only). With --more, also those of other layers
# that exercise them, when this machine builds them (urdfdom, KDL, the apps): more killing power,
# and more to rebuild for every mutant of a core header.
required=(gravcomp_core_test gravcomp_no_allocation_test test_control test_control_allocation
          test_identification test_identification_allocation)
optional=()
$more && optional=(urdf_envelope_tool_test urdf_kdl_crosscheck_test urdf_raven_test test_identify_tool)

if [ ! -f "$build/build.ninja" ]; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
  # -O1: most of a mutant's cost is recompiling what includes its header, and -O1 compiles the
  # Eigen code faster than -O3 (the tests do not time anything).
  cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
    -DGRAVCOMP_BUILD_TESTS=ON -DGRAVCOMP_BUILD_BENCHMARKS=OFF "${launcher[@]}" >"$logs/configure.log" 2>&1 ||
    { tail -20 "$logs/configure.log" >&2; die "configuring the copy failed (log: $logs/configure.log)"; }
fi
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$workdir}  # the same hits from any work directory
all_targets=$(ninja -C "$build" -t targets all 2>/dev/null | cut -d: -f1)
programs=()
for t in "${required[@]}" "${optional[@]}"; do
  if grep -qx "test-bin/$t" <<<"$all_targets"; then programs+=("$t")
  elif [[ " ${required[*]} " == *" $t "* ]]; then die "the build has no $t (is GoogleTest installed?)"; fi
done

build_programs() {  # log file
  ninja -C "$build" -j "$jobs" "${programs[@]}" >"$1" 2>&1
}
stamp() { stat -c %y "$build/test-bin/$1" 2>/dev/null; }
run_program() {  # program timeout log -> the program's status (124: timed out)
  (cd "$build" && GTEST_COLOR=no timeout -k 10 "$2" "test-bin/$1" --gtest_brief=1 --gtest_fail_fast) >"$3" 2>&1
}

echo "mutants: ${#chosen[@]} of ${#names[@]} from $list; tree copied to ${src#"$root"/}, built in ${build#"$root"/}"
build_programs "$logs/baseline-build.log" ||
  { tail -30 "$logs/baseline-build.log" >&2; die "the unmutated copy does not build (log: $logs/baseline-build.log)"; }
# Each program's time unmutated sets its timeout: a mutant that makes it hang is killed.
declare -A limit=()
for p in "${programs[@]}"; do
  t0=$SECONDS
  run_program "$p" 1800 "$logs/baseline-$p.log" ||
    { tail -30 "$logs/baseline-$p.log" >&2; die "$p fails on the unmutated tree: fix that first (log: $logs/baseline-$p.log)"; }
  limit[$p]=$(( (SECONDS - t0) * 10 + 60 ))
done
echo "baseline: ${programs[*]} build and pass ($((SECONDS - start_time)) s)"

# --- the mutants -------------------------------------------------------------------------------
mutated_file=''
restore() {
  [ -n "$mutated_file" ] || return 0
  cp "$workdir/original" "$src/$mutated_file"  # a new time stamp: ninja rebuilds what it touched
  mutated_file=''
}
trap restore EXIT
trap 'exit 130' INT TERM

# The programs in the order to try them on a mutant of `file`: its own layer's first. Each is
# built only when the ones before it did not kill the mutant.
ordered_programs() {
  local first=gravcomp_
  case "$1" in
    lib/control/*) first=test_control ;;
    lib/identification/*) first=test_identification ;;
  esac
  for p in "${programs[@]}"; do [[ $p == "$first"* ]] && echo "$p"; done
  for p in "${programs[@]}"; do [[ $p == "$first"* ]] || echo "$p"; done
}

# Sets verdict and detail for mutant k, applied to the copy.
judge_mutant() {
  local name=${names[$1]} p before status failed ran=0
  verdict='' detail=''
  for p in $(ordered_programs "${files[$1]}"); do
    before=$(stamp "$p")
    if ! ninja -C "$build" -j "$jobs" "$p" >"$logs/$name-build.log" 2>&1; then
      # Only a compiler's error counts: a build stopped from outside is tried once more.
      if ! grep -q 'error:' "$logs/$name-build.log" && ! ninja -C "$build" -j "$jobs" "$p" >"$logs/$name-build.log" 2>&1; then
        grep -q 'error:' "$logs/$name-build.log" || die "building $p for $name stopped without a compiler error (log: $logs/$name-build.log)"
      fi
      if grep -q 'error:' "$logs/$name-build.log"; then
        verdict='killed (does not compile)'
        return
      fi
    fi
    [ "$(stamp "$p")" != "$before" ] || continue  # not relinked: the same program as unmutated
    ran=$((ran + 1))
    run_program "$p" "${limit[$p]}" "$logs/$name-$p.log"
    status=$?
    if [ $status -eq 124 ] || [ $status -eq 137 ]; then
      verdict=killed detail=" [$p: timed out after ${limit[$p]} s]"
      return
    elif [ $status -ne 0 ]; then
      failed=$(grep -m1 -o '\[  FAILED  \] [^ ,]*' "$logs/$name-$p.log" | sed 's/\[  FAILED  \] //')
      verdict=killed detail=" [$p: ${failed:-exit status $status}]"
      return
    fi
  done
  verdict=SURVIVED
  [ $ran -gt 0 ] || detail=' [no test program depends on it]'
}

killed=0 survived=0
survivors=()
for k in "${chosen[@]}"; do
  f=${files[$k]}
  IFS= read -r -d '' text <"$src/$f"
  cp "$src/$f" "$workdir/original"
  mutated_file=$f
  printf '%s' "${text/"${finds[$k]}"/"${replaces[$k]}"}" >"$src/$f"
  judge_mutant "$k"
  printf '%-26s %s: %s%s\n' "$verdict" "${names[$k]}" "${whys[$k]}" "$detail"
  if [ "$verdict" = SURVIVED ]; then
    survived=$((survived + 1))
    survivors+=("${names[$k]}")
  else
    killed=$((killed + 1))
  fi
  restore
  build_programs "$logs/restore-build.log" ||
    { tail -30 "$logs/restore-build.log" >&2; die "the copy does not build again after ${names[$k]} was undone"; }
done
trap - EXIT

elapsed=$((SECONDS - start_time))
echo "${#chosen[@]} mutants: $killed killed, $survived survived ($((elapsed / 60)) min $((elapsed % 60)) s)"
[ $survived -eq 0 ] || { echo "survivors: ${survivors[*]} (logs in ${logs#"$root"/})"; exit 1; }
exit 0
}

main "$@"

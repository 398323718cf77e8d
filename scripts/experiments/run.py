"""Runs the experiment plan with gravcomp-experiment, in parallel on the machine's cores, longest
runs first, printing progress; each run's JSON goes to OUT/runs/NAME.json. Then writes the report.

usage: run.py BUILD_DIR OUT_DIR [--only GROUP,...]"""

import concurrent.futures
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plan  # noqa: E402
import report  # noqa: E402


def expected_seconds(run):
    # For ordering only: the simulated length the arguments ask for.
    args = run["args"]
    if "--duration" in args:
        return float(args[args.index("--duration") + 1])
    if "cartesian" in args:
        return 12.5
    if "poses" in args:
        return 31.0
    return 5.0


def main():
    build, out = sys.argv[1], sys.argv[2]
    only = None
    groups = sorted({r["group"] for r in plan.plan()})
    if "--only" in sys.argv:
        at = sys.argv.index("--only") + 1
        if at >= len(sys.argv):
            print("experiments: --only needs groups: " + ",".join(groups), file=sys.stderr)
            return 2
        only = set(sys.argv[at].split(","))
        unknown = only - set(groups)
        if unknown:
            print(f"experiments: unknown group(s) {','.join(sorted(unknown))}; the groups are {','.join(groups)}", file=sys.stderr)
            return 2
    binary = os.path.join(build, "bin", "gravcomp-experiment")
    runs_dir = os.path.join(out, "runs")
    os.makedirs(runs_dir, exist_ok=True)
    runs = [r for r in plan.plan() if only is None or r["group"] in only]
    runs.sort(key=expected_seconds, reverse=True)
    workers = max(1, os.cpu_count() or 1)
    print(f"experiments: {len(runs)} runs on {workers} cores", flush=True)
    started = time.time()
    failures = []

    def one(run):
        path = os.path.join(runs_dir, run["name"] + ".json")
        try:
            proc = subprocess.run([binary, "--name", run["name"], "--json", path] + run["args"], capture_output=True, text=True,
                                  timeout=900)
        except subprocess.TimeoutExpired:
            proc = subprocess.CompletedProcess([], 124, "", f"gravcomp-experiment: {run['name']}: no result within 900 s")
        return run, proc

    done = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        for run, proc in pool.map(one, runs):
            done += 1
            status = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else ""
            if proc.returncode != 0:
                failures.append((run["name"], status))
            print(f"[{done}/{len(runs)} {time.time() - started:5.0f} s] {status}", flush=True)
    if failures:
        for name, status in failures:
            print(f"experiments: {name} failed: {status}", file=sys.stderr)
        return 1
    results = {}
    for run in plan.plan():
        path = os.path.join(runs_dir, run["name"] + ".json")
        if os.path.exists(path) and (only is None or run["group"] in only):
            with open(path) as f:
                results[run["name"]] = json.load(f)
            results[run["name"]]["group"] = run["group"]
            results[run["name"]]["args"] = run["args"]
    report.write(results, out, time.time() - started, workers)
    print(f"experiments: wrote {os.path.join(out, 'report.md')} in {time.time() - started:.0f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The Python package's speed, for bench/report.py: run by it with the build's venv.

    python bench/python_bench.py --build-dir build [--pinocchio-python build/bench-venv/bin/python]

On the same arms (the RAVEN II URDF, N = 3, and the benchmark's random chain, N = 7) and the same
configurations:
  - arm.compensation(q, g) per call, against the C++ call it wraps timed in C++ on the same arm
    and arrays: the binding's overhead is the difference;
  - arm.compensation_batch(Q, G) at K = 100 000, against the C++ batch on the same arrays;
  - Pinocchio's computeGeneralizedGravity from Python (PyPI's pin), in its own process and venv
    (pin's wheel bundles its own urdfdom, whose symbols clash with Debian's), setting
    model.gravity on every call as a moving base requires, after checking that it agrees.
Writes <build-dir>/bench/python_bench.json.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def median_per_call(function, calls, rounds):
    """Median over `rounds` passes of the time per call of function(*args) for each args in calls (ns)."""
    samples = []
    for _ in range(rounds):
        start = time.perf_counter_ns()
        for args in calls:
            function(*args)
        samples.append((time.perf_counter_ns() - start) / len(calls))
    return statistics.median(samples)


def configurations(np, arm, count, seed):
    rng = np.random.default_rng(seed)
    lower = np.maximum(arm.lower, -np.pi)
    upper = np.minimum(arm.upper, np.pi)
    q = rng.uniform(lower, upper, size=(count, arm.num_joints))
    tilt = rng.uniform(-0.3, 0.3, size=(count, 2))
    g = np.column_stack([9.81 * np.sin(tilt[:, 0]), 9.81 * np.sin(tilt[:, 1]), -9.81 * np.cos(tilt[:, 0]) * np.cos(tilt[:, 1])])
    return np.ascontiguousarray(q), np.ascontiguousarray(g)


def time_arm(gravcomp, np, label, urdf, rounds):
    """Python and C++ timed in alternation, round by round, so that a neighbour's load hits both alike."""
    arm = gravcomp.load_urdf(urdf)
    q, g = configurations(np, arm, 256, 7)
    calls = [(np.array(qk), np.array(gk)) for qk, gk in zip(q, g)]  # separate contiguous arrays, as a loop would hold
    big_q, big_g = configurations(np, arm, 100_000, 8)
    single_python, single_cpp, batch_python, batch_cpp = [], [], [], []
    for _ in range(rounds):
        single_python.append(median_per_call(arm.compensation, calls, 1))
        single_cpp.append(gravcomp._gravcomp._time_compensation(arm, q, g, 1))
        start = time.perf_counter_ns()
        arm.compensation_batch(big_q, big_g)
        batch_python.append((time.perf_counter_ns() - start) / len(big_q))
        batch_cpp.append(gravcomp._gravcomp._time_batch(arm, big_q, big_g, 1))
    python_ns, cpp_ns = statistics.median(single_python), statistics.median(single_cpp)
    expected = np.array([arm.compensation(qk, gk) for qk, gk in calls])
    return {
        "label": label, "urdf": os.path.abspath(urdf), "n": arm.num_joints, "joint_names": arm.joint_names,
        "python_ns": python_ns, "cpp_ns": cpp_ns, "overhead_ns": python_ns - cpp_ns,
        "batch_python_ns": statistics.median(batch_python), "batch_cpp_ns": statistics.median(batch_cpp),
        "batch_path": gravcomp.batch_path, "q": q.tolist(), "g": g.tolist(), "tau": expected.tolist(),
    }


def run_pinocchio(python, cases, build_dir, rounds):
    """Pinocchio in its own process: {label: result} or {"skipped": why}."""
    if not python or not os.path.exists(python):
        return {"skipped": "no Pinocchio venv (pip install pin failed or was not tried)"}
    path = os.path.join(build_dir, "bench", "pinocchio_cases.json")
    with open(path, "w") as f:
        json.dump(cases, f)
    out = os.path.join(build_dir, "bench", "pinocchio_bench.json")
    result = subprocess.run([python, os.path.join(HERE, "pinocchio_bench.py"), path, out, str(rounds)], capture_output=True, text=True)
    if result.returncode != 0:
        return {"skipped": "Pinocchio's benchmark failed: " + (result.stderr.strip().splitlines() or ["?"])[-1]}
    with open(out) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build-dir", default=os.path.join(HERE, "..", "build"))
    parser.add_argument("--pinocchio-python", help="a python with pin installed (its own venv)")
    parser.add_argument("--rounds", type=int, default=31)
    args = parser.parse_args()
    build_dir = os.path.abspath(args.build_dir)
    sys.path.insert(0, os.path.join(build_dir, "python"))
    import numpy as np
    import gravcomp

    arms = [("raven N=3", os.path.join(HERE, "..", "urdf", "raven_left.urdf")),
            ("random N=7", os.path.join(build_dir, "bench", "urdf", "random_n7.urdf"))]
    results = [time_arm(gravcomp, np, label, urdf, args.rounds) for label, urdf in arms if os.path.exists(urdf)]
    cases = [{key: r[key] for key in ("label", "urdf", "n", "joint_names", "q", "g", "tau")} for r in results]
    pinocchio = run_pinocchio(args.pinocchio_python, cases, build_dir, args.rounds)
    for r in results:
        for key in ("q", "g", "tau"):
            del r[key]
    out = os.path.join(build_dir, "bench", "python_bench.json")
    with open(out, "w") as f:
        json.dump({"arms": results, "pinocchio": pinocchio}, f, indent=1)
    print(json.dumps({"arms": results, "pinocchio": pinocchio}, indent=1))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Pinocchio's computeGeneralizedGravity from Python, for bench/python_bench.py, in a venv with
PyPI's pin (its own process: pin bundles its own urdfdom).

    python pinocchio_bench.py CASES.json OUT.json ROUNDS

CASES.json: [{"label", "urdf", "joint_names", "q" (K x n), "g" (K x 3), "tau" (gravcomp's, K x n)}].
For each case: the model from the URDF, gravity set on every call (a moving base), the torques
checked against gravcomp's before anything is timed; a disagreement fails the run.
"""

import json
import statistics
import sys
import time

import numpy as np
import pinocchio as pin


def pinocchio_configuration(model, q):
    """gravcomp's joint values as Pinocchio's q: a continuous joint is (cos, sin) there."""
    out = pin.neutral(model)
    for joint, value in zip(model.joints[1:], q):
        if joint.nq == 2:
            out[joint.idx_q:joint.idx_q + 2] = (np.cos(value), np.sin(value))
        else:
            out[joint.idx_q] = value
    return out


def main():
    cases_path, out_path, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
    with open(cases_path) as f:
        cases = json.load(f)
    results = {"version": pin.__version__}
    for case in cases:
        model = pin.buildModelFromUrdf(case["urdf"])
        data = model.createData()
        names = list(model.names)[1:]
        if names != case["joint_names"]:
            sys.exit("pinocchio_bench: %s: Pinocchio's joints %s are not gravcomp's %s" % (case["label"], names, case["joint_names"]))
        calls = [(pinocchio_configuration(model, q), np.array(g)) for q, g in zip(case["q"], case["g"])]
        worst = 0.0
        for (q, g), expected in zip(calls, case["tau"]):
            model.gravity.linear = g
            worst = max(worst, float(np.abs(pin.computeGeneralizedGravity(model, data, q) - np.array(expected)).max()))
        scale = max(1.0, float(np.abs(np.array(case["tau"])).max()))
        if worst > 1e-9 * scale:
            sys.exit("pinocchio_bench: %s: Pinocchio and gravcomp disagree by %.3g" % (case["label"], worst))

        def one(q, g):
            model.gravity.linear = g
            pin.computeGeneralizedGravity(model, data, q)

        samples = []
        for _ in range(rounds):
            start = time.perf_counter_ns()
            for q, g in calls:
                one(q, g)
            samples.append((time.perf_counter_ns() - start) / len(calls))
        results[case["label"]] = {"python_ns": statistics.median(samples), "agreement": worst}
    with open(out_path, "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Plots the CSV files of `gravcomp-log csv LOG OUTDIR` into PNGs in OUTDIR.

    /usr/bin/python3 scripts/plot_log.py OUTDIR

Makes (each only when its channels have data; a missing channel is reported and skipped):
  joint_errors.png   GRAVCOMP_STATUS position_error per joint
  torque_terms.png   GRAVCOMP_STATUS pd, sg, dg, exact and total per joint
  accelerometer.png  GRAVCOMP_ACCEL specific force components and magnitude
  hold_torque.png    GRAVCOMP_TRUTH hold_torque vs the commanded total (GRAVCOMP_STATUS total, or
                     GRAVCOMP_COMMAND torque without a status channel)

Needs only Debian's python3-matplotlib (Agg backend, no display). Use /usr/bin/python3: a python3
earlier on PATH (e.g. pyenv) may lack matplotlib.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(outdir, channel):
    """Columns of OUTDIR/CHANNEL.csv as {name: [float]} (NaN for empty cells), or None if no rows."""
    path = os.path.join(outdir, channel + ".csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None
    header = rows[0]
    cols = {name: [] for name in header}
    for row in rows[1:]:
        for name, cell in zip(header, row):
            try:
                cols[name].append(float(cell) if cell != "" else math.nan)
            except ValueError:
                cols[name].append(math.nan)  # text columns (names) are not plotted
    return cols


def plant_time(cols):
    """Seconds on the plant's (simulation) clock: state_utime for the controller's messages, utime
    for the plant's; the log's receive time when neither is there."""
    for key in ("state_utime", "utime"):
        if key in cols and cols[key] and max(cols[key]) < 1e15:  # not a wall-clock stamp
            return [u * 1e-6 for u in cols[key]]
    return cols["t"]


def joint_count(cols, prefix):
    n = 0
    while "%s_%d" % (prefix, n) in cols:
        n += 1
    return n


def joint_labels(outdir, n):
    """Joint names from GRAVCOMP_DESCRIPTION.csv if there is one, else 'joint 1' ... 'joint n'."""
    labels = ["joint %d" % (i + 1) for i in range(n)]
    path = os.path.join(outdir, "GRAVCOMP_DESCRIPTION.csv")
    if os.path.exists(path):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if rows:
            for i in range(n):
                name = rows[-1].get("joint_name_%d" % i, "")
                if name:
                    labels[i] = "joint %d (%s)" % (i + 1, name)
    return labels


def per_joint_figure(n, title):
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.6 * n + 0.8), sharex=True, squeeze=False)
    fig.suptitle(title)
    return fig, [row[0] for row in axes]


def save(fig, outdir, name, made):
    fig.tight_layout()
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    made.append(path)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr if len(argv) != 2 else sys.stdout)
        return 0 if len(argv) == 2 else 2
    outdir = argv[1]
    if not os.path.isdir(outdir):
        print("plot_log.py: %s is not a directory (run gravcomp-log csv LOG %s first)" % (outdir, outdir),
              file=sys.stderr)
        return 2
    made = []
    status = load(outdir, "GRAVCOMP_STATUS")
    accel = load(outdir, "GRAVCOMP_ACCEL")
    truth = load(outdir, "GRAVCOMP_TRUTH")
    command = load(outdir, "GRAVCOMP_COMMAND")

    if status is None:
        print("plot_log.py: no GRAVCOMP_STATUS data: skipping joint_errors.png and torque_terms.png")
    else:
        n = joint_count(status, "position_error")
        labels = joint_labels(outdir, n)
        t = plant_time(status)
        if n:
            fig, axes = per_joint_figure(n, "Joint position error (target - measured), GRAVCOMP_STATUS")
            for i, ax in enumerate(axes):
                ax.plot(t, status["position_error_%d" % i], lw=1)
                ax.set_ylabel("rad or m")
                ax.set_title(labels[i], fontsize=9)
                ax.grid(True, alpha=0.3)
            axes[-1].set_xlabel("plant time (s)")
            save(fig, outdir, "joint_errors.png", made)

            fig, axes = per_joint_figure(n, "Controller terms, GRAVCOMP_STATUS")
            for i, ax in enumerate(axes):
                for term, style in (("pd", "-"), ("sg", "--"), ("dg", "-."), ("exact", ":"), ("total", "-")):
                    ax.plot(t, status["%s_%d" % (term, i)], style, lw=1.6 if term == "total" else 1, label=term)
                ax.set_ylabel("N m or N")
                ax.set_title(labels[i], fontsize=9)
                ax.grid(True, alpha=0.3)
                ax.legend(loc="upper right", fontsize=8, ncol=5)
            axes[-1].set_xlabel("plant time (s)")
            save(fig, outdir, "torque_terms.png", made)
        else:
            print("plot_log.py: GRAVCOMP_STATUS has no joints: skipping its plots")

    if accel is None:
        print("plot_log.py: no GRAVCOMP_ACCEL data: skipping accelerometer.png")
    else:
        fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
        fig.suptitle("Accelerometer specific force (a - g, sensor frame), GRAVCOMP_ACCEL")
        for axis in "xyz":
            axes[0].plot(plant_time(accel), accel["specific_force_" + axis], lw=1, label=axis)
        axes[0].set_ylabel("m/s^2")
        axes[0].legend(loc="upper right", fontsize=8, ncol=3)
        axes[0].grid(True, alpha=0.3)
        axes[1].plot(plant_time(accel), accel["magnitude"], lw=1, color="k", label="|f|")
        axes[1].set_ylabel("|f| (m/s^2)")
        axes[1].set_xlabel("t (s)")
        axes[1].grid(True, alpha=0.3)
        save(fig, outdir, "accelerometer.png", made)

    commanded, commanded_name, commanded_prefix = None, "", ""
    if status is not None and joint_count(status, "total"):
        commanded, commanded_name, commanded_prefix = status, "commanded total (GRAVCOMP_STATUS)", "total"
    elif command is not None and joint_count(command, "torque"):
        commanded, commanded_name, commanded_prefix = command, "commanded (GRAVCOMP_COMMAND)", "torque"
    if truth is None:
        print("plot_log.py: no GRAVCOMP_TRUTH data: skipping hold_torque.png")
    else:
        n = joint_count(truth, "hold_torque")
        if commanded is not None:
            n = max(n, joint_count(commanded, commanded_prefix))
        if n == 0:
            print("plot_log.py: GRAVCOMP_TRUTH has no joints: skipping hold_torque.png")
    if truth is not None and n > 0:
        labels = joint_labels(outdir, n)
        fig, axes = per_joint_figure(n, "Torque that holds the pose (plant truth) vs what was commanded")
        for i, ax in enumerate(axes):
            if "hold_torque_%d" % i in truth:
                ax.plot(plant_time(truth), truth["hold_torque_%d" % i], lw=1.6, label="hold torque (GRAVCOMP_TRUTH)")
            if commanded is not None and "%s_%d" % (commanded_prefix, i) in commanded:
                ax.plot(plant_time(commanded), commanded["%s_%d" % (commanded_prefix, i)], "--", lw=1, label=commanded_name)
            ax.set_ylabel("N m or N")
            ax.set_title(labels[i], fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper right", fontsize=8)
        axes[-1].set_xlabel("plant time (s)")
        save(fig, outdir, "hold_torque.png", made)

    for path in made:
        print("wrote", path)
    if not made:
        print("plot_log.py: nothing to plot in", outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

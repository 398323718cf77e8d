"""Calibrate an arm's masses from a log of the running system: the static holds in an LCM log
(gravcomp-log holds' code), the identification (gravcomp-identify's), and a before/after figure of
how well the nominal and the identified model predict the torques that held each pose.

    python calibrate_from_log.py run.lcmlog --urdf urdf/raven_left.urdf [--out calibration.png]
                                 [--out-urdf identified.urdf]

The log is what lcm-logger records beside gravcomp-plant and gravcomp-controller --target identify
(see the README's "Calibrate your robot").
"""

import argparse

import numpy as np

import gravcomp


def predicted(arm, holds):
    """The torque each model says holds each pose, with the accelerometer level on the base."""
    return np.array([arm.compensation(q, gravcomp.apparent_gravity(f)) for q, f in zip(holds["q"], holds["f"])])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="an LCM log of the apps (lcm-logger)")
    parser.add_argument("--urdf", required=True, help="the nominal model")
    parser.add_argument("--out", default="calibration.png", help="the figure (calibration.png)")
    parser.add_argument("--out-urdf", help="write the identified URDF here")
    args = parser.parse_args()

    holds = gravcomp.holds_from_log(args.log)
    arm = gravcomp.load_urdf(args.urdf)
    result = gravcomp.identify(arm, holds)
    print("%d holds, rank %d of %d, condition %.3g" % (result.holds, result.rank, result.parameter_count, result.condition))
    for combination in result.kept_nominal:
        print("kept nominal: " + combination)

    measured = holds["tau"]
    before, after = predicted(arm, holds), predicted(result.chain, holds)
    print("%-12s %14s %14s" % ("joint", "RMS nominal", "RMS identified"))
    for i, name in enumerate(arm.joint_names):
        rms_before = float(np.sqrt(np.mean((measured[:, i] - before[:, i]) ** 2)))
        rms_after = float(np.sqrt(np.mean((measured[:, i] - after[:, i]) ** 2)))
        print("%-12s %14.6g %14.6g" % (name, rms_before, rms_after))
    if args.out_urdf:
        result.write_urdf(args.out_urdf)
        print("wrote %s" % args.out_urdf)

    plot(arm.joint_names, measured, before, after, args.out)
    print("wrote %s" % args.out)


def plot(joint_names, measured, before, after, path):
    """Predicted against measured hold torque, one panel per joint: on the diagonal is right."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, len(joint_names), figsize=(4 * len(joint_names), 3.6), squeeze=False)
    for i, axis in enumerate(axes[0]):
        axis.plot(measured[:, i], before[:, i], "o", label="nominal", alpha=0.7)
        axis.plot(measured[:, i], after[:, i], "x", label="identified")
        low, high = float(measured[:, i].min()), float(measured[:, i].max())
        axis.plot([low, high], [low, high], "k-", linewidth=0.8)
        axis.set(xlabel="measured hold torque", ylabel="predicted", title=joint_names[i])
        axis.grid(True)
        axis.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=100)

if __name__ == "__main__":
    main()

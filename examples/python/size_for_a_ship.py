"""Size an arm's actuators for a ship: the worst static holding torque of each joint (and, for the
RAVEN II, each motor) as the sea state grows, with the base rolling up to TILT degrees and heaving
within +-HEAVE m/s^2.

    python size_for_a_ship.py                                   # the RAVEN II left arm
    python size_for_a_ship.py --urdf robot.urdf --tilt 25 --heave 3 --out ship.png

Prints the worst cases at the full sea state and plots each one against the tilt limit (matplotlib).
"""

import argparse

import gravcomp


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--urdf", help="the arm (default: the built-in RAVEN II left arm)")
    parser.add_argument("--tilt", type=float, default=20.0, help="largest roll or pitch, degrees (20)")
    parser.add_argument("--heave", type=float, default=2.0, help="largest vertical acceleration, m/s^2 (2)")
    parser.add_argument("--surge", type=float, default=1.0, help="largest horizontal acceleration, m/s^2 (1)")
    parser.add_argument("--payload", type=float, default=0.0, help="a tool payload of up to this many kg (0)")
    parser.add_argument("--grid", type=int, default=12, help="sweep points per joint (12)")
    parser.add_argument("--out", default="ship.png", help="the figure (ship.png)")
    args = parser.parse_args()

    arm = gravcomp.load_urdf(args.urdf) if args.urdf else gravcomp.raven("left")
    payload = ("tool", args.payload) if args.payload > 0 else None
    env = gravcomp.envelope(arm, args.tilt, accel_vertical=(-args.heave, args.heave), accel_horizontal=args.surge,
                            payload=payload, grid=args.grid)
    level = gravcomp.envelope(arm, 0.0, payload=payload, grid=args.grid)

    print("%-12s %12s %12s %8s" % ("output", "worst", "level", "ratio"))
    for worst, still in zip(env.joints + env.motors, level.joints + level.motors):
        print("%-12s %12.4f %12.4f %8.2f  %s" % (worst["name"], worst["worst_torque"], still["worst_torque"],
                                                 worst["worst_torque"] / still["worst_torque"], worst["unit"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, 2 if env.motors else 1, figsize=(10 if env.motors else 6, 4), squeeze=False)
    for axis, outputs, title in zip(axes[0], (env.joints, env.motors), ("joints", "motors")):
        for output in outputs:  # curve: [tilt limit (deg), worst case there] pairs
            tilt, worst = zip(*output["curve"])
            axis.plot(tilt, worst, marker="o", label="%s (%s)" % (output["name"], output["unit"]))
        axis.set_xlabel("tilt limit (deg)")
        axis.set_ylabel("worst holding torque")
        axis.set_title("%s: heave +-%g m/s^2, surge %g m/s^2" % (title, args.heave, args.surge))
        axis.grid(True)
        axis.legend()
    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print("wrote %s" % args.out)


if __name__ == "__main__":
    main()

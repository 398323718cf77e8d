"""The examples in examples/python run and print what the library computes."""

import os
import subprocess
import sys

import pytest

import gravcomp
from conftest import SOURCE_DIR
from test_logs import recorded_log  # noqa: F401  (the fixture: a log the apps record)

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run_example(name, *args, cwd):
    pytest.importorskip("matplotlib", reason="the examples plot with matplotlib (Debian: python3-matplotlib)")
    # The gravcomp this test imported (the build tree's, or the installed one), for the example too.
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(gravcomp.__file__)))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=os.pathsep.join([package_root, os.environ.get("PYTHONPATH", "")]))
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True, text=True, cwd=cwd, env=env,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_size_for_a_ship_prints_the_envelope_and_plots_it(tmp_path):
    out = run_example("size_for_a_ship.py", "--tilt", "12", "--heave", "1.5", "--surge", "0.5", "--grid", "5", "--out", "ship.png",
                      cwd=tmp_path)
    png = tmp_path / "ship.png"
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    env = gravcomp.envelope(gravcomp.raven("left"), 12.0, accel_vertical=(-1.5, 1.5), accel_horizontal=0.5, grid=5)
    rows = {line.split()[0] + (" " + line.split()[1] if line.startswith("motor") else ""): line.split()
            for line in out.splitlines()[1:-1]}
    for output in env.joints + env.motors:
        printed = rows[output["name"]]
        worst = float(printed[2] if output["name"].startswith("motor") else printed[1])
        assert worst == pytest.approx(output["worst_torque"], abs=5e-5)


@pytest.mark.skipif(not (gravcomp.has_lcm and gravcomp.has_urdf), reason="the example reads an LCM log and a URDF (this build lacks one)")
def test_calibrate_from_log_identifies_and_plots(tmp_path, request):
    """A log recorded here (test_logs.py's fixture: a lockstep plant and the controller's
    --target identify --poses 2), then the example: holds, identification, before/after."""
    log = request.getfixturevalue("recorded_log")
    urdf = str(SOURCE_DIR / "urdf" / "raven_left.urdf")
    out = run_example("calibrate_from_log.py", log, "--urdf", urdf, "--out", "calibration.png", "--out-urdf", "identified.urdf",
                      cwd=tmp_path)
    png = tmp_path / "calibration.png"
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    result = gravcomp.identify(gravcomp.load_urdf(urdf), gravcomp.holds_from_log(log))
    assert ("%d holds, rank %d of %d" % (result.holds, result.rank, result.parameter_count)) in out
    assert (tmp_path / "identified.urdf").read_text() == result.urdf
    # The example's own RMS per joint equals the identification's (it predicts with the same arms).
    rows = {line.split()[0]: line.split() for line in out.splitlines() if line.split() and line.split()[0] in result.chain.joint_names}
    for i, name in enumerate(result.chain.joint_names):
        assert float(rows[name][2]) == pytest.approx(result.residual_rms[i], rel=1e-5, abs=1e-12)
        assert float(rows[name][1]) == pytest.approx(result.residual_rms_nominal[i], rel=1e-5, abs=1e-12)

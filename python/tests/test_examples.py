"""The examples in examples/python run and print what the library computes."""

import os
import subprocess
import sys

import pytest

import gravcomp
from conftest import SOURCE_DIR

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

#!/usr/bin/env bash
# ctest python.pip_install: what the README tells a user to do, from this source tree into a fresh
# venv: `pip install --no-build-isolation .` (offline, from the wheelhouse scripts/python-env.sh
# filled), then the installed package is imported and used outside the tree. Also checks that the
# wheel held the module and the Python files and nothing else, and that the module carries the
# library statically (no libgravcomp*.so to find at run time).
#   pip_install.sh SOURCE_DIR WHEELHOUSE PYTHON WORK_DIR
set -euo pipefail
source_dir=$1 wheels=$2 python=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
"$python" -m venv "$work/venv"
pip=("$work/venv/bin/pip" --disable-pip-version-check --quiet)
"${pip[@]}" install --no-index --find-links "$wheels" scikit-build-core nanobind numpy
# -O1: this test is about the install (pyproject, scikit-build-core, what the wheel holds); the
# optimized module's numbers are the pytest suite's, on the build tree. It halves the compile.
CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2} "${pip[@]}" install --no-build-isolation --no-index --find-links "$wheels" \
  --config-settings=cmake.define.CMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" "$source_dir"

cd "$work"  # not the source tree: the installed package, not python/gravcomp, is imported
"$work/venv/bin/python" - <<'PY'
import pathlib, subprocess, sys
import numpy as np
import gravcomp
from importlib import metadata

package = pathlib.Path(gravcomp.__file__).parent
assert "site-packages" in str(package), package
files = sorted(str(f) for f in metadata.files("gravcomp") if not str(f).startswith("gravcomp-"))
unexpected = [f for f in files if not (f == "gravcomp/__init__.py" or (f.startswith("gravcomp/_gravcomp") and f.endswith(".so"))
                                     or f.startswith("gravcomp/__pycache__/"))]
assert not unexpected, "the wheel holds more than the module and the Python files: %s" % unexpected
module = next(package.glob("_gravcomp*.so"))
linked = subprocess.run(["ldd", str(module)], capture_output=True, text=True).stdout
assert "libgravcomp" not in linked, linked
# What another bookworm machine must have: the C++ runtime, urdfdom's runtime packages
# (liburdfdom-model3.0, libconsole-bridge1.0, libtinyxml2.6.2v5) and LCM's (liblcm1, with
# libglib2.0-0 and libpcre2-8-0), nothing from this build.
allowed = ("linux-vdso", "ld-linux", "libc.so", "libm.so", "libstdc++", "libgcc_s", "libpthread", "libdl.so",
           "liburdfdom_model", "libconsole_bridge", "libtinyxml", "liblcm", "libglib-2.0", "libpcre2-8")
foreign = [line.strip() for line in linked.splitlines() if line.strip() and not any(name in line for name in allowed)]
assert not foreign, "the module needs more than Debian's runtime packages: %s" % foreign

arm = gravcomp.raven("left")
tau = arm.compensation(np.array([0.5, 1.2, 0.4]), np.array([0.0, 0.0, -9.81]))
assert tau.shape == (3,) and np.isfinite(tau).all() and abs(tau[2]) > 1.0, tau
try:
    arm.compensation([0.5, 1.2], [0.0, 0.0, -9.81])
    raise SystemExit("a wrong shape did not raise")
except ValueError as error:
    assert "has 2 entries" in str(error)
print("installed gravcomp from the source tree: %s (%s), files %s" % (package, gravcomp.batch_path, files))
PY

#!/usr/bin/env bash
# The Python environment the build and the tests use, under build/ (never the system Python):
#   build/python-wheels/  nanobind, scikit-build-core, numpy, pytest and what they need, from PyPI
#                         (the pip-install test installs from it into a fresh venv, offline)
#   build/python-venv/    a venv of Debian's python3 (python3-venv, python3-dev) that also sees
#                         Debian's numpy and matplotlib (python3-matplotlib: the examples' plots),
#                         with nanobind, scikit-build-core and pytest installed
# Safe to run again: it downloads and installs only what is missing. Prints the venv's python.
#   bash scripts/python-env.sh [BUILD_DIR]      (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
wheels=$build/python-wheels
venv=$build/python-venv
# Debian's interpreter, the one python3-dev has headers for (a pyenv or conda python3 on PATH may not).
python=/usr/bin/python3
[ -x "$python" ] || python=$(command -v python3)
packages=(nanobind scikit-build-core numpy pytest)

mkdir -p "$wheels"
if [ ! -f "$wheels/.complete" ]; then
  echo "python-env: downloading ${packages[*]} into $wheels" >&2
  "$python" -m pip --version >/dev/null 2>&1 || [ -x "$venv/bin/pip" ] || "$python" -m venv --system-site-packages "$venv" >&2
  downloader=("$python" -m pip)
  "$python" -m pip --version >/dev/null 2>&1 || downloader=("$venv/bin/pip")
  for attempt in 1 2 3; do
    if "${downloader[@]}" download --quiet --disable-pip-version-check -d "$wheels" "${packages[@]}" >&2; then
      touch "$wheels/.complete"
      break
    fi
    echo "python-env: download failed (attempt $attempt of 3)" >&2
    sleep $((attempt * 5))
  done
  [ -f "$wheels/.complete" ] || { echo "python-env: cannot download ${packages[*]} from PyPI" >&2; exit 1; }
fi
[ -x "$venv/bin/python" ] || "$python" -m venv --system-site-packages "$venv" >&2
if ! "$venv/bin/python" -c "import nanobind, numpy, pytest, scikit_build_core" 2>/dev/null; then
  # numpy from PyPI only where Debian's is missing: Debian's matplotlib is built against Debian's numpy.
  wanted=(nanobind scikit-build-core pytest)
  "$venv/bin/python" -c "import numpy" 2>/dev/null || wanted+=(numpy)
  "$venv/bin/pip" install --quiet --disable-pip-version-check --no-index --find-links "$wheels" "${wanted[@]}" >&2
fi
echo "$(cd "$venv" && pwd)/bin/python"

#!/usr/bin/env bash
# A venv under build/ with Pinocchio from PyPI (pin), for the benchmark's comparison; separate
# from build/python-venv because pin bundles its own urdfdom and Boost. Prints the venv's python,
# or says in one line why there is none and exits 1.
#   bash scripts/pinocchio-env.sh [BUILD_DIR]      (default build)
set -uo pipefail
cd "$(dirname "$0")/.."
venv=${1:-build}/bench-venv
python=/usr/bin/python3
[ -x "$python" ] || python=$(command -v python3)
if ! "$venv/bin/python" -c "import pinocchio" 2>/dev/null; then
  { [ -x "$venv/bin/pip" ] || "$python" -m venv "$venv"; } >&2 &&
    "$venv/bin/pip" install --quiet --disable-pip-version-check pin >&2 ||
    { echo "bench: Pinocchio (pip install pin) could not be installed into $venv: its comparison is skipped" >&2; exit 1; }
fi
echo "$(cd "$venv" && pwd)/bin/python"

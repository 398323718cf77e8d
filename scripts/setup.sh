#!/usr/bin/env bash
# Installs, from Debian's packages, whatever this project needs and the machine lacks.
# Safe to run again: it installs nothing when everything is there. Debian bookworm; needs root or sudo.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev liburdfdom-dev libgtest-dev                 # the library, its loader and tests
  libsimbody-dev                                            # the validation harness
  liblcm-dev liblcm-bin liblcm-java default-jdk-headless libjchart2d-java   # LCM apps and lcm-spy
  libbenchmark-dev liborocos-kdl-dev libkdl-parser-dev      # benchmarks and the KDL cross-check
  python3 python3-matplotlib python3-numpy                  # plots
  python3-dev python3-venv                                  # the Python package (its build and tests, in a venv)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

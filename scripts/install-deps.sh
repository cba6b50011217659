#!/usr/bin/env bash
# Installs, with apt-get, exactly the Debian packages playful needs that are missing:
# the compiler, CMake, pkg-config, the libraries, ffmpeg and gnuplot as programs,
# clang-format-14 for the format check, and for playful-sweep Python 3 (3.11 on Debian 12),
# GNU parallel, Slurm and munge (scripts/slurm-local.sh), and for the Python module
# (docs/python.md) pybind11, the Python headers, numpy, pytest, venv, setuptools and wheel (pip
# install offline), pandas and matplotlib (load_run's DataFrames, the docs' sweep example), and
# for the replay viewer (docs/viewer.md) chromium, nodejs and npm; then scripts/install-web.sh
# installs the viewer's npm packages (three, playwright-core) into build/web.
# Idempotent: installs nothing when everything is there. Uses sudo when not run as root.
set -euo pipefail

packages=(
  g++ make cmake pkg-config
  libode-dev libeigen3-dev libosmesa6-dev libegl-dev libegl-mesa0
  libgtest-dev libbenchmark-dev libpng-dev zlib1g-dev libcli11-dev nlohmann-json3-dev
  ffmpeg gnuplot-nox clang-format-14
  python3 parallel slurm-wlm munge
  pybind11-dev python3-dev python3-numpy python3-pytest python3-venv python3-setuptools
  python3-wheel python3-pandas python3-matplotlib
  chromium nodejs npm
)
root=$(cd "$(dirname "$0")/.." && pwd)

missing=()
for p in "${packages[@]}"; do
  # a node.js that brings its own npm (not Debian's package) conflicts with Debian's npm
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exec "$root/scripts/install-web.sh"
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "error: not root and no sudo to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
"$root/scripts/install-web.sh"

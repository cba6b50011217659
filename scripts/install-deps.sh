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
#   install-deps.sh            everything the demo and the tests need
#   install-deps.sh --library  the library and the programs alone: the compiler, CMake, the
#                              libraries, ffmpeg and gnuplot (build with -DPLAYFUL_BUILD_TESTS=OFF
#                              -DPLAYFUL_BUILD_BENCHMARKS=OFF); no Python, Slurm, browser or npm
#   install-deps.sh --print [--library]   the packages it checks, one a line; installs nothing
set -euo pipefail

library=(
  g++ make cmake pkg-config
  libode-dev libeigen3-dev libosmesa6-dev libegl-dev libegl-mesa0
  libpng-dev zlib1g-dev libcli11-dev nlohmann-json3-dev
  ffmpeg gnuplot-nox
)
rest=(
  libgtest-dev libbenchmark-dev clang-format-14
  python3 parallel slurm-wlm munge
  pybind11-dev python3-dev python3-numpy python3-pytest python3-venv python3-setuptools
  python3-wheel python3-pandas python3-matplotlib
  chromium nodejs npm
)
root=$(cd "$(dirname "$0")/.." && pwd)
only_library=false print=false
for arg in "$@"; do
  case $arg in
    --library) only_library=true ;;
    --print) print=true ;;
    *) echo "error: install-deps.sh: unknown option '$arg' (--library, --print)" >&2; exit 2 ;;
  esac
done
packages=("${library[@]}")
$only_library || packages+=("${rest[@]}")
if $print; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
# the viewer's npm packages, for the whole set only
web() { $only_library || "$root/scripts/install-web.sh"; }

missing=()
for p in "${packages[@]}"; do
  # a node.js that brings its own npm (not Debian's package) conflicts with Debian's npm
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  web
  exit 0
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
web

#!/usr/bin/env bash
# Installs the built package into a scratch prefix, builds the outside project examples/my_robot
# against it with find_package(playful), and runs it for a few simulated seconds; checks that
# playful-sweep is installed with the programs.
#   install.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 source=$2 scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
# the sweep tool is installed beside the programs
test -x "$scratch/prefix/bin/playful-sweep"
cmake -S "$source/examples/my_robot" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/build" -j 2 >/dev/null
"$scratch/build/my_robot" --simtime 3s --quiet --out "$scratch/run" --no-plots
grep -q '"status": "ok"' "$scratch/run/summary.json"
test "$(wc -l < "$scratch/run/series.csv")" -gt 10
echo "install: the outside project built against the installed package and ran"

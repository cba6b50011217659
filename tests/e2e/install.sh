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
# the sweep tool is installed beside the programs, and imports the package's pure modules from
# the prefix with a bare python3 (no PYTHONPATH, whether or not the build has the Python module)
test -x "$scratch/prefix/bin/playful-sweep"
if command -v python3 >/dev/null && python3 -c "import tomllib" 2>/dev/null; then
  mkdir -p "$scratch/sweep"
  printf 'program = "crawler"\nsimtime = "1s"\nseeds = "1-2"\n' >"$scratch/sweep/spec.toml"
  (cd "$scratch" && env -u PYTHONPATH python3 prefix/bin/playful-sweep plan sweep/spec.toml --out sweep/out) |
    grep -q "^plan: 2 runs"
  (cd "$scratch" && env -u PYTHONPATH python3 prefix/bin/playful-sweep status sweep/out) |
    grep -q "^2 runs: 0 done, 0 running, 0 failed, 2 missing$"
  echo "install: playful-sweep planned and counted a sweep with the installed package"
fi
cmake -S "$source/examples/my_robot" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/build" -j 2 >/dev/null
"$scratch/build/my_robot" --simtime 3s --quiet --out "$scratch/run" --no-plots
grep -q '"status": "ok"' "$scratch/run/summary.json"
test "$(wc -l < "$scratch/run/series.csv")" -gt 10
# the outside program's replay carries three.js from the installed library alone: when the build
# embedded it, the program names no file of the build's (the source tree may be gone)
if [ -f "$build/web/node_modules/three/build/three.cjs" ] ||
   [ -f "$source/build/web/node_modules/three/build/three.cjs" ]; then
  env -u PLAYFUL_THREE_JS "$scratch/build/my_robot" --simtime 1s --quiet --no-plots --replay \
    --out "$scratch/replay" 2>"$scratch/replay.err"
  if grep -q 'three.js not found' "$scratch/replay.err"; then
    echo "FAIL: the outside program's replay has no three.js: $(cat "$scratch/replay.err")"; exit 1
  fi
  test "$(stat -c %s "$scratch/replay/replay/three.js")" -gt 1000000
  if grep -q 'node_modules/three' "$scratch/build/my_robot"; then
    echo "FAIL: the outside program names the build's three.cjs"; exit 1
  fi
  echo "install: the outside program's replay has three.js embedded"
fi
# the Python package, when the build has it, imports from the prefix and steps an experiment
module=
if [ -d "$build/python/playful" ]; then
  module=$(find "$build/python/playful" -maxdepth 1 -name '_playful*.so' | head -n 1)
fi
if [ -n "$module" ]; then
  site=$(find "$scratch/prefix" -type d -name site-packages | head -n 1)
  test -f "$site/playful/__init__.py" && test -f "$site/playful/$(basename "$module")"
  python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
  (cd "$scratch" && PYTHONPATH="$site" "$python" -c '
import playful, sys
assert playful.__file__.startswith(sys.argv[1]), playful.__file__
e = playful.Experiment("sphere", seed=1).step(50)
assert e.steps == 50 and e.sensors.shape == (6,)
' "$site")
  echo "install: the Python package imported from the prefix and stepped"
fi
echo "install: the outside project built against the installed package and ran"

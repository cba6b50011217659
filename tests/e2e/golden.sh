#!/usr/bin/env bash
# Behaviour held fixed: every program at seed 1 for 3 simulated minutes must write a series.csv
# and a summary.json "metrics" block whose SHA-256 sums are the ones in golden.sha256. A change
# that moves any number in the dynamics, the controller or the metrics fails here; a change made
# on purpose updates the file (run with --print) and says why in its commit.
#   golden.sh BIN_DIR SCRATCH_DIR [--print]
set -uo pipefail
bin=$1 scratch=$2 print=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"
mkdir -p "$scratch"

# the runs: a name, then the program and its arguments
runs=(
  "dog_barriers|dog_barriers"
  "hippodog|hippodog"
  "snake_planar|snake --set snake.kind=planar"
  "snake_servo3d|snake --set snake.kind=servo3d"
  "snake_flatfoot|snake --set snake.kind=flatfoot"
  "snake_hurling|snake --set snake.kind=hurling"
  "sphere|sphere"
  "wheeled|wheeled"
  "crawler|crawler"
  "stamper|stamper"
  "long_snake|long_snake"
  "hexapod|hexapod"
  "one_dim|one_dim"
)

# metrics_block FILE: the "metrics" object of a summary.json, as written (two-space indent,
# keys sorted), so that its hash covers every metric's name and value
metrics_block() { sed -n '/^  "metrics": {$/,/^  },\{0,1\}$/p' "$1"; }

actual=$scratch/actual.sha256
: >"$actual"
for run in "${runs[@]}"; do
  name=${run%%|*}
  read -r -a cmd <<<"${run#*|}"
  out=$scratch/$name
  if ! "$bin/${cmd[0]}" "${cmd[@]:1}" --quiet --no-plots --simtime 3m --seed 1 --out "$out" \
      >"$scratch/$name.log" 2>&1; then
    echo "FAIL: $name exited non-zero: $(tail -n 2 "$scratch/$name.log")"
    exit 1
  fi
  series=$(sha256sum <"$out/series.csv" | cut -d' ' -f1)
  metrics=$(metrics_block "$out/summary.json" | sha256sum | cut -d' ' -f1)
  echo "$name series $series" >>"$actual"
  echo "$name metrics $metrics" >>"$actual"
done

if [ "$print" = "--print" ]; then
  cat "$actual"
  exit 0
fi
if diff -u "$here/golden.sha256" "$actual"; then
  echo "golden: all $(wc -l <"$actual") sums match"
else
  echo "FAIL: the sums above differ from tests/e2e/golden.sha256 (- expected, + now)"
  exit 1
fi

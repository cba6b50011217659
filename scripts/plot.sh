#!/usr/bin/env bash
# (Re)makes the PNG plots of a run from its series.csv (or series.csv.gz), as the run draws them: the series is
# reduced to the same time bins, plot.gp is written again and gnuplot draws sensors.png,
# motors.png, learning.png and track.png (the one_dim program's plot.gp draws one_dim.png).
# Uses the playful-plot program named by $PLAYFUL_PLOT, else the build's (build/bin/), else the
# one on PATH.
#   scripts/plot.sh RUN_DIR
# Exit status: 0 plots written; 1 gnuplot is missing or failed; 2 a bad argument or run folder.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

fail() {
  local code=$1
  shift
  printf 'error: %s\n' "$*" >&2
  exit "$code"
}

[ "$#" -eq 1 ] || fail 2 "usage: scripts/plot.sh RUN_DIR (a run's output folder, e.g. out/demo)"
dir=$1
[ -n "$dir" ] || fail 2 "the run folder is an empty path"
[ -e "$dir" ] || fail 2 "'$dir' does not exist"
[ -d "$dir" ] || fail 2 "'$dir' is not a folder"
[ -f "$dir/series.csv" ] || [ -f "$dir/series.csv.gz" ] ||
  fail 2 "'$dir' holds no series.csv nor series.csv.gz: not the output folder of a run"
[ -w "$dir" ] || fail 2 "'$dir' is not writable: the plots are written next to series.csv"
command -v gnuplot >/dev/null 2>&1 || fail 1 "gnuplot not found: install it (Debian: sudo apt-get install gnuplot-nox)"
plot=${PLAYFUL_PLOT:-$root/build/bin/playful-plot}
[ -x "$plot" ] || plot=$(command -v playful-plot || true)
[ -n "$plot" ] || fail 1 "playful-plot not found: build playful (scripts/build.sh) or install it"

before=$(date +%s)
"$plot" "$dir" || exit $?

made=()
for f in "$dir"/*.png; do
  [ -f "$f" ] || continue
  [ "$(stat -c %Y -- "$f")" -ge "$before" ] && made+=("$(basename -- "$f")")
done
[ "${#made[@]}" -gt 0 ] || fail 1 "gnuplot ran but wrote no PNG into '$dir'"
printf 'plot: %s in %s\n' "${made[*]}" "$dir"

#!/usr/bin/env bash
# (Re)makes the PNG plots of a run from its series.csv, with gnuplot and the plot.gp script that
# every run writes into its output folder (sensors.png, motors.png, learning.png, track.png; the
# one_dim program writes one_dim.png).
#   scripts/plot.sh RUN_DIR
# Exit status: 0 plots written; 1 gnuplot is missing or failed; 2 a bad argument or run folder.
set -euo pipefail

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
[ -f "$dir/series.csv" ] || fail 2 "'$dir' holds no series.csv: not the output folder of a run"
if [ ! -f "$dir/plot.gp" ]; then
  fail 2 "'$dir' holds no plot.gp: the run was made with --no-plots; run it again without --no-plots to get plot.gp"
fi
[ -w "$dir" ] || fail 2 "'$dir' is not writable: the plots are written next to series.csv"
command -v gnuplot >/dev/null 2>&1 || fail 1 "gnuplot not found: install it (Debian: sudo apt-get install gnuplot-nox)"

# plot.gp names its files relative to the run folder
before=$(date +%s)
(cd -- "$dir" && gnuplot plot.gp) || fail 1 "gnuplot failed on '$dir/plot.gp'"

made=()
for f in "$dir"/*.png; do
  [ -f "$f" ] || continue
  [ "$(stat -c %Y -- "$f")" -ge "$before" ] && made+=("$(basename -- "$f")")
done
[ "${#made[@]}" -gt 0 ] || fail 1 "gnuplot ran but wrote no PNG into '$dir'"
printf 'plot: %s in %s\n' "${made[*]}" "$dir"

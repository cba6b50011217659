#!/usr/bin/env bash
# The plots of docs/guided.md, drawn with gnuplot from the held-out runs that scripts/results.sh
# made (OUT/<group>/runs.tsv and the runs' series.csv, modes.csv and summary.json) into
# docs/images/guided/, by the report's python3 -m playful.report.guided (python/playful/report/
# guided.py). A plot whose groups have not run is left as it was.
#   scripts/guided-pictures.sh [OUT]   (OUT: out/results by default)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/out/results}
command -v gnuplot >/dev/null || {
  echo "error: gnuplot is not installed (scripts/install-deps.sh installs it)" >&2
  exit 2
}
PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}" \
  python3 -m playful.report.guided "$out" "$root/docs/images/guided"

#!/usr/bin/env bash
# The hippodog's falls against its activity over the bodies tried on the tuning seeds (issue 17):
# runs the tuning specs scripts/results/tuning/hippodog_*.toml and hippodog_dog.toml into
# out/tuning/<spec>/ (a run already done is not run again; all of them take about an hour on 2
# cores), then plots each setting's median fallen fraction against its median activity while
# standing into docs/images/hippodog_frontier.png and prints the settings that meet the fall goal
# (python3 -m playful.report.frontier, python/playful/report/frontier.py).
#   scripts/hippodog-frontier.sh [--jobs N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs)
      jobs=${2:?--jobs needs a number}
      shift 2
      ;;
    *)
      echo "error: unknown argument '$1' (known: --jobs N)" >&2
      exit 2
      ;;
  esac
done
command -v gnuplot >/dev/null || {
  echo "error: gnuplot is not installed (scripts/install-deps.sh installs it)" >&2
  exit 2
}
sweep=$root/build/bin/playful-sweep
[ -x "$sweep" ] || {
  echo "error: $sweep is missing (scripts/build.sh builds it)" >&2
  exit 2
}

# the sweeps, one folder per spec
specs=()
for spec in "$root"/scripts/results/tuning/hippodog_*.toml; do
  specs+=("$(basename "$spec" .toml)")
done
for name in "${specs[@]}"; do
  "$sweep" run "$root/scripts/results/tuning/$name.toml" --out "$root/out/tuning/$name" \
    --jobs "$jobs" | tail -n 1
done

mkdir -p "$root/docs/images"
PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}" python3 -m playful.report.frontier \
  "$root/out/tuning" "$root/docs/images/hippodog_frontier.png" "${specs[@]}"

#!/usr/bin/env bash
# Runs the paper's experiments over several seeds, then makes the tables and pictures of
# docs/results.md (its blocks <!-- report: NAME -->; the text around them is kept) and the plots
# of docs/guided.md (scripts/guided-pictures.sh).
#   scripts/results.sh [--quick] [--jobs N] [--only NAME,...]
# Each group of runs is a sweep (docs/sweeps.md): scripts/results/NAME.toml runs into OUT/NAME/
# with `playful-sweep run`, N at a time, and `playful-sweep collect` writes its full statistics
# (OUT/NAME/sweep.md, sweep.csv, survival.png). The report (python3 -m playful.report, the
# package in python/) then makes the document's blocks by the table definitions in
# scripts/results/tables/. BIN (default build/bin) holds the programs and playful-sweep, OUT
# (default out/results) gets the groups' folders. --quick runs each experiment for 1/30 of its
# time, to try the script; --only runs the named groups alone and makes anew only the tables that
# read no other group, and the mode pictures of the bodies those groups run: every other table
# and picture stays as the document has it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$root/build/bin}
out=${OUT:-$root/out/results}
specs=$root/scripts/results
jobs=2 scale=1 only= quick=
usage() { echo "usage: $0 [--quick] [--jobs N] [--only NAME,...]" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --quick) scale=30 quick=1 ;;
    --jobs)
      [ $# -ge 2 ] || usage
      [[ $2 =~ ^[1-9][0-9]*$ ]] || { echo "error: --jobs '$2': not a positive whole number" >&2; exit 2; }
      jobs=$2; shift ;;
    --only)
      [[ $# -ge 2 && $2 =~ ^[A-Za-z0-9_]+(,[A-Za-z0-9_]+)*$ ]] || {
        echo "error: --only takes group names separated by commas (scripts/results/NAME.toml)" >&2
        exit 2
      }
      only=$2; shift ;;
    *) usage ;;
  esac
  shift
done
# the report is the playful package's (pure Python 3.11, the source tree's): install python3 if
# it is missing
command -v python3 >/dev/null || {
  as_root=(); [ "$(id -u)" -ne 0 ] && as_root=(sudo)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends python3
}
sweep=$bin/playful-sweep
[ -f "$sweep" ] || { echo "error: $sweep not built (set BIN)" >&2; exit 2; }
report() { PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}" python3 -m playful.report "$@"; }
# the document's blocks and the table definitions must match before anything runs
report check "$root/docs/results.md" --tables "$specs/tables"

# the groups: every spec in scripts/results/, or the ones --only names. Every figure of the
# tables comes from held-out seeds (11-30 for the dog, 11-20 for the others), on which no setting
# was chosen; the tuning seeds (1-10 for the dog, 1-5 for the hippodog), on which
# dog.damping_factor and the rest were chosen, are groups of their own, tabled apart
groups=()
if [ -n "$only" ]; then
  IFS=, read -r -a groups <<<"$only"
  for g in "${groups[@]}"; do
    [ -f "$specs/$g.toml" ] || { echo "error: --only: no group '$g' (scripts/results/$g.toml)" >&2; exit 2; }
  done
else
  for f in "$specs"/*.toml; do groups+=("$(basename "$f" .toml)"); done
fi
mkdir -p "$out"

# the spec each group runs: with --quick, a copy in OUT/quick-specs/ whose simtime is 1/30 of
# the spec's, in whole seconds
spec_of() {
  local g=$1 t n
  [ "$scale" -eq 1 ] && { echo "$specs/$g.toml"; return; }
  t=$(sed -n 's/^simtime = "\(.*\)"$/\1/p' "$specs/$g.toml")
  [[ $t =~ ^([0-9]+)([smh]?)$ ]] || {
    echo "error: scripts/results/$g.toml: --quick needs a line simtime = \"N\", \"Ns\", \"Nm\" or \"Nh\"" >&2
    exit 2
  }
  n=${BASH_REMATCH[1]}
  case ${BASH_REMATCH[2]} in m) n=$((n * 60)) ;; h) n=$((n * 3600)) ;; esac
  mkdir -p "$out/quick-specs"
  sed "s/^simtime = \".*\"$/simtime = \"$((n / scale))s\"/" "$specs/$g.toml" >"$out/quick-specs/$g.toml"
  echo "$out/quick-specs/$g.toml"
}
# every spec is checked (with its program) before any group runs: a bad one stops here
declare -A spec
for g in "${groups[@]}"; do
  spec[$g]=$(spec_of "$g")
  python3 "$sweep" plan "${spec[$g]}" --out "$out/$g" >/dev/null
done
# run them, group by group; a failed run (exit status 1) is reported in the tables, not fatal
failed=()
for g in "${groups[@]}"; do
  echo "results: $g"
  rc=0
  python3 "$sweep" run "${spec[$g]}" --out "$out/$g" --jobs "$jobs" || rc=$?
  case $rc in
    0) ;;
    1) failed+=("$g") ;;
    *) exit "$rc" ;;
  esac
  python3 "$sweep" collect "$out/$g"
done
for g in "${failed[@]}"; do
  echo "results: some runs of $g failed: python3 $sweep status $out/$g" >&2
done

# the tables and the pictures of docs/results.md, then the plots of docs/guided.md
report write "$out" "$root/docs/results.md" --tables "$specs/tables" --bin "$bin" \
  ${only:+--only "$only"} ${quick:+--quick}
"$root/scripts/guided-pictures.sh" "$out"

#!/usr/bin/env bash
# A sweep on this machine with GNU parallel: 4 stamper runs, 2 at a time; one is stopped with
# SIGTERM mid-run (it writes its checkpoint and ends interrupted), so the run fails; the rerun
# (parallel's --resume-failed on its joblog) runs that row only, from its checkpoint, and leaves
# the other runs untouched; then collect. A SIGTERM to playful-sweep run stops parallel and the
# programs. Skipped (exit 77) when GNU parallel or Python 3.11 is missing.
#   sweep_parallel.sh BIN_DIR SCRATCH_DIR
set -uo pipefail
bin=$(cd "$1" && pwd) scratch=$2
skip() {
  echo "SKIP: $*"
  exit 77
}
command -v parallel >/dev/null || skip "GNU parallel not found (scripts/install-deps.sh installs it)"
python3 -c 'import tomllib' 2>/dev/null || skip "python3 with tomllib (3.11) not found"

rm -rf "$scratch"
mkdir -p "$scratch"
cd "$scratch" || exit 1
failures=0 passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }
sweep() { python3 "$bin/playful-sweep" "$@"; }

cat >sweep.toml <<'SPEC'
program = "stamper"
simtime = "20m"
seeds = "1-4"
checkpoint_every = "1m"
args = ["--no-plots"]
SPEC

sweep run sweep.toml --out s --jobs 2 >run1.log 2>&1 &
runner=$!
# row 3's program is stopped once it has written a checkpoint (runs.tsv: its folder in s/)
row3=$(pwd -P)/s/$(for _ in $(seq 1 100); do [ -f s/runs.tsv ] && break; sleep 0.1; done
  awk -F'\t' 'NR == 4 {print $NF}' s/runs.tsv)
for _ in $(seq 1 300); do
  [ -f "$row3/checkpoint.json" ] && break
  sleep 0.1
done
[ -f "$row3/checkpoint.json" ] && pass || fail "row 3 wrote no checkpoint within 30 s"
pid=$(pgrep -f -x ".*/stamper .*--out $row3 .*" | head -1)
[ -n "$pid" ] && kill -TERM "$pid" && pass || fail "row 3's program not found running"

# a second sweep into the folder meanwhile is refused
sweep run sweep.toml --out s --jobs 1 >busy.log 2>&1
[ $? -eq 2 ] && grep -q 'another sweep is running into this folder' busy.log && pass ||
  fail "a second sweep was not refused: $(cat busy.log)"

wait "$runner"
code=$?
[ "$code" -eq 1 ] && pass || fail "the run with an interrupted row exited $code, not 1: $(cat run1.log)"
grep -q '^run: 4 runs: 3 done, 0 running, 1 failed, 0 missing$' run1.log && pass || fail "run1: $(cat run1.log)"
sweep status s >status1.log
grep -q '^4 runs: 3 done, 0 running, 1 failed, 0 missing$' status1.log && pass || fail "status: $(cat status1.log)"
grep -q "failed: .*-s3 (interrupted)" status1.log && pass || fail "status names no failed row 3"
[ "$(awk -F'\t' 'NR > 1 && $7 != 0' s/joblog.tsv | wc -l)" -eq 1 ] && pass || fail "joblog: $(cat s/joblog.tsv)"

# the rerun runs row 3 alone, from its checkpoint
md5sum s/runs/*/summary.json | grep -v "$(basename "$row3")" >others.md5
lines=$(wc -l <s/joblog.tsv)
sweep run sweep.toml --out s --jobs 2 >run2.log 2>&1
code=$?
[ "$code" -eq 0 ] && pass || fail "the rerun exited $code: $(cat run2.log)"
grep -q '^run: 4 runs, 3 already done, 1 to run' run2.log && pass || fail "run2: $(cat run2.log)"
[ "$(tail -n +$((lines + 1)) s/joblog.tsv | awk -F'\t' '{print $1 ":" $7}')" = "3:0" ] && pass ||
  fail "the rerun ran other rows than 3: $(cat s/joblog.tsv)"
md5sum --quiet -c others.md5 && pass || fail "the rerun touched another run"
grep -q '"resumed"' "$row3/summary.json" && pass || fail "row 3 was not resumed from its checkpoint"
[ -f "$row3/part-1/checkpoint.json" ] && [ -f "$row3/part-1/summary.json" ] && pass ||
  fail "the first part of row 3 was not kept in part-1/"

# a third run has nothing to do
sweep run sweep.toml --out s --jobs 2 >run3.log 2>&1 && grep -q '4 already done, 0 to run' run3.log && pass ||
  fail "run3: $(cat run3.log)"

sweep collect s >collect.log 2>&1 || fail "collect: $(cat collect.log)"
[ "$(grep -c ',ok,' s/sweep.csv)" -eq 4 ] && pass || fail "sweep.csv has not 4 ok rows"
[ "$(wc -l <s/sweep.csv)" -eq 5 ] && pass || fail "sweep.csv has not 4 rows"
grep -q '| mean_activity | 4 |' s/sweep.md && pass || fail "sweep.md has no statistics of 4 runs"

# a changed spec planned first and then run: its rows run, whatever the old joblog says of the
# same row numbers
sed 's/^simtime = .*/simtime = "2m"/' sweep.toml >short.toml
sweep plan short.toml --out s >plan2.log 2>&1 || fail "plan of the changed spec: $(cat plan2.log)"
sweep run short.toml --out s --jobs 2 >run4.log 2>&1 || fail "run of the changed spec: $(cat run4.log)"
grep -q '^run: 4 runs: 4 done, 0 running, 0 failed, 0 missing$' run4.log && pass ||
  fail "the changed spec's runs did not run: $(cat run4.log)"
[ "$(ls s/joblog.*.tsv 2>/dev/null | wc -l)" -eq 1 ] && pass || fail "the old plan's joblog was not kept apart"

# a SIGTERM to playful-sweep alone (its own session, so that nothing else gets it) stops parallel
# and the programs: each writes an interrupted summary and exits with 130; then playful-sweep
# exits with 130. None of the sweep's processes is left (zombies aside)
sed 's/^simtime = .*/simtime = "1h"/; s/^seeds = .*/seeds = "1-2"/' sweep.toml >long.toml
python3 -c 'import os, sys; os.setsid(); os.execvp(sys.argv[1], sys.argv[1:])' \
  python3 "$bin/playful-sweep" run long.toml --out t --jobs 2 >term.log 2>&1 &
runner=$!
living() { # the sweep's living processes: its session's
  for p in $(pgrep -s "$runner"); do
    case $(ps -o stat= -p "$p" 2>/dev/null) in Z* | '') ;; *) echo "$p" ;; esac
  done
}
# both programs run, and catch the stop signals: they do before they open series.csv.part
started() {
  local n=0 f
  for f in t/runs/*/series.csv.part; do [ -f "$f" ] && n=$((n + 1)); done
  [ "$n" -eq 2 ] && [ "$(pgrep -s "$runner" -f -x ".*/stamper .*--out .*/t/runs/.*" | wc -l)" -eq 2 ]
}
for _ in $(seq 1 300); do
  started && break
  sleep 0.1
done
started && pass || fail "the two long runs did not start within 30 s: $(cat term.log)"
kill -TERM "$runner"
for _ in $(seq 1 100); do
  kill -0 "$runner" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$runner" 2>/dev/null; then
  fail "playful-sweep run still runs 10 s after its SIGTERM"
  kill -KILL "$runner"
fi
wait "$runner"
code=$?
[ "$code" -eq 130 ] && pass || fail "playful-sweep run exited $code after its SIGTERM, not 130: $(cat term.log)"
left=$(living)
[ -z "$left" ] && pass || fail "left running after the SIGTERM: $(ps -o pid=,args= -p "${left//$'\n'/,}")"
for p in $left; do kill -KILL "$p" 2>/dev/null; done
[ "$(grep -l '"status": "interrupted"' t/runs/*/summary.json | wc -l)" -eq 2 ] && pass ||
  fail "the stopped runs wrote no interrupted summary: $(cat t/runs/*/summary.json)"
[ "$(grep -l '"exit_code": 130' t/runs/*/sweep-run.json | wc -l)" -eq 2 ] && pass ||
  fail "the stopped programs did not exit with 130"
grep -q '^run: 2 runs: 0 done, 0 running, 2 failed, 0 missing$' term.log && pass || fail "term: $(cat term.log)"

echo "sweep_parallel: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# A real Slurm sweep on a one-node cluster that this test starts (scripts/slurm-local.sh) and
# stops by the daemons' pids: 4 stamper runs submitted as a job array, one task cancelled with
# scancel mid-run (it writes its checkpoint), the others waited for; the resubmission is an
# array of that row only, resumes it from its checkpoint and leaves the other runs untouched;
# then collect. Skipped (exit 77) when not root or Slurm, munge or Python 3.11 are missing.
#   sweep_slurm.sh BIN_DIR SOURCE_DIR SCRATCH_DIR
set -uo pipefail
bin=$(cd "$1" && pwd) source=$(cd "$2" && pwd) scratch=$3
skip() {
  echo "SKIP: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "the local Slurm cluster runs as root: run this test as root"
export PATH=$PATH:/usr/sbin
for tool in sbatch squeue scancel slurmctld slurmd munged mungekey; do
  command -v "$tool" >/dev/null || skip "$tool not found (scripts/install-deps.sh installs slurm-wlm and munge)"
done
python3 -c 'import tomllib' 2>/dev/null || skip "python3 with tomllib (3.11) not found"

rm -rf "$scratch"
mkdir -p "$scratch"
cd "$scratch" || exit 1
failures=0 passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }
sweep() { python3 "$bin/playful-sweep" "$@"; }

# the cluster: its own folder and ports, stopped on every way out
PLAYFUL_SLURM_DIR=$(mktemp -d /tmp/playful-slurm-test.XXXXXX)
export PLAYFUL_SLURM_DIR PLAYFUL_SLURM_PORT=${PLAYFUL_SLURM_TEST_PORT:-16817}
stop() { "$source/scripts/slurm-local.sh" stop >/dev/null 2>&1 || true; }
trap stop EXIT
conf=$("$source/scripts/slurm-local.sh" start) || { echo "FAIL: slurm-local.sh start"; exit 1; }
eval "$conf"
[ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ] && pass || fail "start printed no SLURM_CONF"
"$source/scripts/slurm-local.sh" status | grep -q 'sinfo: .* idle' && pass || fail "status: the node is not idle"

cat >sweep.toml <<'EOF'
program = "stamper"
simtime = "20m"
seeds = "1-4"
checkpoint_every = "1m"
args = ["--no-plots"]
EOF

sweep submit sweep.toml --out s --max-running 2 -- --job-name=sweep-test >submit.log 2>&1 ||
  fail "submit: $(cat submit.log)"
grep -q '^#SBATCH --array=1-4%2$' s/sweep.sbatch && pass || fail "sweep.sbatch: no --array=1-4%2"
grep -q 'submit: job [0-9]*, array 1-4%2 (4 of 4 runs)' submit.log && pass || fail "submit: $(cat submit.log)"
job=$(awk -F'\t' 'NR == 2 {print $1}' s/slurm-jobs.tsv)
[ -n "$job" ] && pass || fail "no job id in slurm-jobs.tsv"

# task 3 is cancelled once its run has written a checkpoint (runs.tsv: its folder in s/)
row3=s/$(awk -F'\t' 'NR == 4 {print $NF}' s/runs.tsv)
for _ in $(seq 1 300); do
  [ -f "$row3/checkpoint.json" ] && break
  sleep 0.1
done
[ -f "$row3/checkpoint.json" ] && pass || fail "task 3 wrote no checkpoint within 30 s"
scancel "${job}_3" || fail "scancel ${job}_3"
timeout 120 python3 "$bin/playful-sweep" status s --wait --interval 0.5 >status1.log 2>&1 ||
  fail "status --wait: $(cat status1.log)"
grep -q '^4 runs: 3 done, 0 running, 1 failed, 0 missing$' status1.log && pass ||
  fail "after the cancel: $(cat status1.log)"
grep -q '"status": "interrupted"' "$row3/summary.json" && pass || fail "row 3 is not interrupted"

# the resubmission runs row 3 only, from its checkpoint
md5sum s/runs/*/summary.json | grep -v "$(basename "$row3")" >others.md5
sweep submit sweep.toml --out s >submit2.log 2>&1 || fail "resubmit: $(cat submit2.log)"
grep -q '^#SBATCH --array=3$' s/sweep.sbatch && pass || fail "resubmission is not row 3 alone: $(grep array s/sweep.sbatch)"
grep -q 'array 3 (1 of 4 runs)' submit2.log && pass || fail "resubmit: $(cat submit2.log)"
timeout 120 python3 "$bin/playful-sweep" status s --wait --interval 0.5 >status2.log 2>&1
grep -q '^4 runs: 4 done, 0 running, 0 failed, 0 missing$' status2.log && pass ||
  fail "after the resubmission: $(cat status2.log)"
md5sum --quiet -c others.md5 && pass || fail "the resubmission touched another run"
grep -q '"resumed"' "$row3/summary.json" && pass || fail "row 3 was not resumed from its checkpoint"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(not (d["resumed_from_s"] > 0 and len(d["attempts"]) == 2))' \
  "$row3/sweep-run.json" && pass || fail "sweep-run.json: $(cat "$row3/sweep-run.json")"
[ "$(ls s/slurm/*.out | wc -l)" -eq 5 ] && pass || fail "expected 5 task logs: $(ls s/slurm)"

# a resubmission of a finished sweep submits nothing
sweep submit sweep.toml --out s >submit3.log 2>&1 && grep -q 'nothing to submit' submit3.log && pass ||
  fail "third submit: $(cat submit3.log)"

sweep collect s >collect.log 2>&1 || fail "collect: $(cat collect.log)"
[ "$(grep -c ',ok,' s/sweep.csv)" -eq 4 ] && pass || fail "sweep.csv has not 4 ok rows"
grep -q 'Resumed from a checkpoint: .*-s3' s/sweep.md && pass || fail "sweep.md names no resumed run"

pids=$(cat "$PLAYFUL_SLURM_DIR"/*.pid)
"$source/scripts/slurm-local.sh" stop 2>/dev/null && pass || fail "slurm-local.sh stop"
trap - EXIT
for pid in $pids; do
  kill -0 "$pid" 2>/dev/null && fail "daemon $pid still runs after stop"
done
[ ! -d "$PLAYFUL_SLURM_DIR" ] && pass || fail "slurm-local.sh stop left its folder"
echo "sweep_slurm: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# Faults made on purpose (docs/reliability.md): a start-up failure over a finished run, a full
# disk (a 2 MB tmpfs the test mounts; skipped where mounting is not allowed), a file size limit,
# two runs into one folder, a re-run into a used folder, gnuplot failing, hanging or missing, and
# the small input mistakes. Every case runs; each failure is one line, and any fails the test.
#   faults.sh BIN_DIR SCRATCH_DIR
set -uo pipefail
bin=$1 scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
cd "$scratch" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
# field NAME FILE: the value of "NAME" in a summary.json, as written
field() { sed -n "s/^  \"$1\": \(.*\),\{0,1\}$/\1/p" "$2" | sed 's/,$//'; }
crawler() { "$bin/crawler" --quiet "$@"; }

# ---- a start-up failure leaves the earlier run as it was
startup_failure() {
  crawler --simtime 2s --no-plots --out keep >/dev/null || fail "startup: first run"
  local before
  before=$(sha256sum keep/series.csv keep/summary.json)
  # a file in the way of frames/, then ffmpeg missing
  echo x >keep/frames
  crawler --simtime 2s --seed 5 --no-plots --frames --out keep 2>err1
  [ $? = 4 ] || fail "startup: frames in the way did not exit 4"
  rm keep/frames
  PATH=/nonexistent "$bin/crawler" --quiet --simtime 2s --seed 5 --no-plots --video --out keep \
    2>err2
  [ $? = 4 ] || fail "startup: ffmpeg missing did not exit 4"
  grep -q ffmpeg err2 || fail "startup: ffmpeg missing said: $(cat err2)"
  [ "$(sha256sum keep/series.csv keep/summary.json)" = "$before" ] ||
    fail "startup: the earlier run's series.csv or summary.json changed"
  [ -z "$(ls keep | grep -v -e '^series.csv$' -e '^summary.json$' -e '^modes.csv$' -e '^.playful.lock$')" ] ||
    fail "startup: left $(ls keep | tr '\n' ' ')"
}

# ---- a full disk: a 2 MB tmpfs
full_disk() {
  mkdir -p small
  if ! mount -t tmpfs -o size=2m tmpfs small 2>/dev/null; then
    echo "note: cannot mount a tmpfs here; the full-disk cases are skipped"
    return
  fi
  # the series fills it: it is abandoned, the summary is written and names it
  crawler --simtime 90s --record-interval 0 --no-plots --out small/series 2>err3
  [ $? = 4 ] || fail "full disk: series did not exit 4"
  [ -f small/series/summary.json ] || fail "full disk: series: no summary.json"
  [ "$(field status small/series/summary.json)" = '"failed"' ] ||
    fail "full disk: series: status $(field status small/series/summary.json)"
  grep -q 'series.csv' err3 || fail "full disk: series: the error does not name it: $(cat err3)"
  [ ! -e small/series/series.csv.part ] && [ ! -e small/series/series.csv ] ||
    fail "full disk: series: a series is left"
  rm -rf small/series
  # the frames fill it: no truncated PNG, the error names the frame
  crawler --simtime 30s --no-plots --frames --out small/frames 2>err4
  [ $? = 4 ] || fail "full disk: frames did not exit 4"
  grep -q 'frame_' err4 || fail "full disk: frames: the error does not name a frame: $(cat err4)"
  local f
  for f in small/frames/frames/*; do
    case $f in *.png) ;; *) fail "full disk: frames: left $f" ;; esac
    # a whole PNG ends with its IEND chunk
    [ "$(tail -c 8 "$f" | od -An -c | tr -d ' ')" = 'IEND256B`202' ] ||
      fail "full disk: frames: $f is truncated"
  done
  [ -f small/frames/summary.json ] || fail "full disk: frames: no summary.json"
  umount small
}

# ---- a file size limit (ulimit -f): a failed write, not a kill
size_limit() {
  (ulimit -f 200 && crawler --simtime 90s --record-interval 0 --no-plots --out limit 2>err5)
  local code=$?
  [ $code = 4 ] || fail "ulimit -f: exit $code, not 4"
  [ "$(field status limit/summary.json 2>/dev/null)" = '"failed"' ] ||
    fail "ulimit -f: no failed summary.json"
  [ ! -e limit/series.csv.part ] || fail "ulimit -f: series.csv.part left"
}

# ---- two runs into one folder: the second is refused, the first keeps its data
two_runs() {
  "$bin/crawler" --quiet --simtime 20m --no-plots --out shared --seed 1 &
  local first=$! i
  # until the first holds the folder
  for i in $(seq 100); do [ -s shared/.playful.lock ] && break; sleep 0.05; done
  crawler --simtime 2s --no-plots --out shared --seed 2 2>err6
  local code=$?
  kill -INT $first
  wait $first
  [ $code = 2 ] || fail "two runs: the second exited $code, not 2"
  grep -q "another run (pid $first)" err6 || fail "two runs: the second said: $(cat err6)"
  [ "$(field seed shared/summary.json)" = 1 ] || fail "two runs: summary.json is not the first's"
}

# ---- a re-run owns its folder: nothing of the earlier run is left
rerun() {
  crawler --simtime 4s --frames --video --replay --checkpoint-every 2s \
    --set memory.enabled=true --set reward.kind=speed --out used --seed 1 >/dev/null ||
    fail "re-run: first run"
  touch used/notes.txt
  crawler --simtime 1s --no-plots --series-format csv.gz --out used --seed 2 ||
    fail "re-run: second run"
  local left
  left=$(cd used && find . -mindepth 1 | LC_ALL=C sort | tr '\n' ' ')
  [ "$left" = "./.playful.lock ./modes.csv ./notes.txt ./series.csv.gz ./summary.json " ] ||
    fail "re-run: the folder holds: $left"
  # resumed into the folder that holds its checkpoint: the checkpoint stays
  crawler --simtime 4s --checkpoint-every 2s --no-plots --out again >/dev/null
  crawler --simtime 5s --no-plots --resume again/checkpoint.json --out again ||
    fail "re-run: resume into its own folder"
  [ -f again/checkpoint.json ] || fail "re-run: the checkpoint resumed from was removed"
}

# ---- gnuplot failing, hanging, missing; a run of no time
plots() {
  mkdir -p fake/fail fake/hang
  printf '#!/bin/sh\ncat >/dev/null\necho "\\"/dev/stdin\\" line 3: broken on purpose" >&2\nexit 1\n' \
    >fake/fail/gnuplot
  printf '#!/bin/sh\nexec sleep 100\n' >fake/hang/gnuplot
  chmod +x fake/fail/gnuplot fake/hang/gnuplot
  PATH=$PWD/fake/fail:$PATH crawler --simtime 2s --out p1 2>err7
  [ $? = 0 ] || fail "plots: a failing gnuplot changed the exit status"
  grep -q 'warning: plots: gnuplot ended with exit code 1: "/dev/stdin" line 3: broken on purpose' \
    err7 || fail "plots: failing gnuplot said: $(cat err7)"
  field plots p1/summary.json | grep -q '^"failed: gnuplot ended' ||
    fail "plots: failing gnuplot: summary says $(field plots p1/summary.json)"
  local start end
  start=$(date +%s)
  PATH=$PWD/fake/hang:$PATH crawler --simtime 2s --out p2 --plot-timeout 1 2>err8
  end=$(date +%s)
  [ $((end - start)) -lt 30 ] || fail "plots: a hanging gnuplot held the run $((end - start)) s"
  grep -q 'took more than 1 s' err8 || fail "plots: hanging gnuplot said: $(cat err8)"
  PATH=/nonexistent "$bin/crawler" --quiet --simtime 2s --out p3 2>err9
  grep -q 'gnuplot not found' err9 || fail "plots: missing gnuplot said: $(cat err9)"
  field plots p3/summary.json | grep -q 'not found' || fail "plots: missing gnuplot: summary"
  if command -v gnuplot >/dev/null; then
    crawler --simtime 0 --out p4 2>err10
    [ "$(field plots p4/summary.json)" = '"ok"' ] || fail "plots: --simtime 0: $(cat err10)"
    [ -s p4/learning.png ] || fail "plots: --simtime 0 drew no learning.png"
  fi
  crawler --simtime 1s --no-plots --out p5
  [ "$(field plots p5/summary.json)" = '"off"' ] || fail "plots: --no-plots is not off"
}

# ---- the small ones: each one line and exit 2
expect2() {
  local want=$1
  shift
  "$@" 2>err11 >/dev/null
  local code=$?
  [ $code = 2 ] || fail "'$*' exited $code, not 2"
  grep -qF -- "$want" err11 || fail "'$*' said: $(cat err11), not: $want"
}
small() {
  crawler --simtime 4s --checkpoint-every 2s --no-plots --out ck >/dev/null
  expect2 "--simtime 1s: below the checkpoint's time 4.0s" \
    crawler --simtime 1s --resume ck/checkpoint.json --out ck2
  [ ! -e ck2 ] || fail "a resume refused left ck2"
  expect2 "is not a boolean (true/false, yes/no, on/off or 1/0)" \
    crawler --set memory.enabled=maybe --out x
  expect2 "'1e-400' is out of the range of a double" crawler --set crawler.mass=1e-400 --out x
  expect2 "'1.5steps' is not a whole number of steps" crawler --simtime 1.5steps --out x
  expect2 "--checkpoint-every: one_dim has no physics world" \
    "$bin/one_dim" --checkpoint-every 1s --out x
  expect2 "--resume: one_dim has no physics world" "$bin/one_dim" --resume ck/checkpoint.json --out x
  expect2 "--frames: one_dim has no physics world" "$bin/one_dim" --frames --out x
  "$bin/one_dim" --params | grep -q '^render\.' && fail "one_dim lists render.* parameters"
  # the frames' size and the modes do not touch the simulation: a resume may change them
  crawler --simtime 6s --no-plots --size 320x240 --frames --set modes.window=2 \
    --resume ck/checkpoint.json --out ck3 || fail "resume with another --size refused"
  [ -f ck3/frames/frame_000000.png ] || fail "resume with another --size drew no frames"
}

startup_failure
full_disk
size_limit
two_runs
rerun
plots
small
if [ $failures -gt 0 ]; then
  echo "faults: $failures failed"
  exit 1
fi
echo "faults: every case passed"

#!/usr/bin/env bash
# The shared command line, seen from outside: every bad input gives exit 2, one line
# "error: ..." naming the bad value, and leaves no output; a good run writes its outputs.
#   command_line.sh BIN_DIR SCRATCH_DIR
set -uo pipefail
bin=$1 scratch=$2
prog=$bin/crawler
rm -rf "$scratch"
mkdir -p "$scratch"
failures=0 passes=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_bad NEEDLE ARGS...: exit 2, one stderr line starting with "error:" containing NEEDLE,
# and no output folder made
expect_bad() {
  local needle=$1; shift
  local out="$scratch/bad"
  rm -rf "$out"
  local err code
  err=$("$prog" --quiet --simtime 1s --out "$out" "$@" 2>&1 >/dev/null)
  code=$?
  if [ $code -ne 2 ]; then fail "$* -> exit $code, expected 2 ($err)"; return; fi
  if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then fail "$* -> not one line: $err"; return; fi
  case "$err" in error:*) ;; *) fail "$* -> '$err' does not start with error:"; return ;; esac
  case "$err" in *"$needle"*) ;; *) fail "$* -> '$err' does not name '$needle'"; return ;; esac
  if [ -e "$out" ]; then fail "$* -> left $out behind"; return; fi
  passes=$((passes + 1))
}

expect_bad "nosuch.key" --set nosuch.key=1
expect_bad "abc" --set world.timestep=abc
expect_bad "world.timestep" --set world.timestep=5
expect_bad "nan" --set world.timestep=nan
expect_bad "inf" --set world.gravity=inf
expect_bad "world.timestep" --set world.timestep=
# a renamed key names its new name
expect_bad "world.step: renamed to world.timestep" --set world.step=0.01
expect_bad "controller.kind: renamed to brain.kind" --set controller.kind=dep
# the brains' parameters moved under brain.<kind>.
expect_bad "controller.epsC: renamed to brain.homeokinesis.epsC" --set controller.epsC=0.2
expect_bad "dep.kappa: renamed to brain.dep.kappa" --set dep.kappa=2
expect_bad "sine.period: renamed to brain.sine.period" --set sine.period=50
expect_bad "constant.value: renamed to brain.constant.value" --set constant.value=0.5
expect_bad "novalue" --set novalue
expect_bad "1.5" --set world.quick_iterations=1.5
expect_bad "maybe" --set experiment.learning=maybe
expect_bad "fast" --set world.stepper=fast
expect_bad "10x" --simtime 10x
expect_bad "-5s" --simtime -5s
expect_bad "abc" --simtime abc
expect_bad "-1" --seed -1
expect_bad "abc" --seed abc
expect_bad "99999999999999999999999" --seed 99999999999999999999999
expect_bad "fps" --fps 0
expect_bad "fps" --fps -3
expect_bad "10x10" --size 10x10
expect_bad "abc" --size abc
expect_bad "--bogus" --bogus
expect_bad "brain.homeokinesis.epsC" --set brain.homeokinesis.epsC=-1
expect_bad "=5" --set =5
expect_bad "1e400" --set world.gravity=1e400
expect_bad "0x10" --set world.gravity=0x10
expect_bad " 9" --set "world.gravity= 9"
expect_bad "-inf" --set world.gravity=-inf
expect_bad "99999999999999999999" --set world.quick_iterations=99999999999999999999
expect_bad "zzz" --set camera.mode=zzz
expect_bad "render.width" --set render.width=5
expect_bad "nan" --simtime nan
expect_bad "inf" --simtime inf
expect_bad "1e300h" --simtime 1e300h
expect_bad "''" --simtime ""
expect_bad "steps_" --simtime 5steps_
expect_bad "1.5" --seed 1.5
expect_bad "''" --seed ""
expect_bad "nan" --fps nan
expect_bad "inf" --fps inf
expect_bad "abc" --fps abc
expect_bad "--replay-fps: 0 is out of range (0, 1000]" --replay --replay-fps 0
expect_bad "--replay-fps: 2000 is out of range" --replay-fps 2000
expect_bad "abc" --replay-fps abc
expect_bad "-1" --record-interval -1
expect_bad "nan" --record-interval nan
expect_bad "640x" --size 640x
expect_bad "640x480x3" --size 640x480x3
expect_bad "100000x100" --size 100000x100
expect_bad "641x480" --video --size 641x480
expect_bad "add --frames or --video" --overlay
expect_bad "overlay.width: 321 is not even" --frames --overlay --set overlay.width=321
expect_bad "--checkpoint-every" --checkpoint-every 0
expect_bad "-1s" --checkpoint-every -1s
expect_bad "--resume" --resume ""
expect_bad "nowhere.json" --resume nowhere.json
expect_bad "error: --series-format: 'x' is not one of csv|csv.gz" --series-format x
expect_bad "--series-format: 'CSV' is not one of csv|csv.gz" --series-format CSV
expect_bad "--series-format: 'gz' is not one of" --series-format gz
expect_bad "--series-format: '' is not one of" --series-format ""

# the output folder: a file in the way, a folder under a file
touch "$scratch/a_file"
err=$("$prog" --quiet --simtime 1s --out "$scratch/a_file" 2>&1 >/dev/null); code=$?
[ $code -eq 2 ] && [[ $err == error:*a_file* ]] && passes=$((passes + 1)) || fail "--out file -> $code $err"
err=$("$prog" --quiet --simtime 1s --out "$scratch/a_file/sub" 2>&1 >/dev/null); code=$?
[ $code -eq 2 ] && [[ $err == error:*a_file* ]] && passes=$((passes + 1)) || fail "--out under a file -> $code $err"

# a folder that cannot be made (nothing can be created under /proc): exit 2, named
err=$("$prog" --quiet --simtime 1s --out /proc/nope/x 2>&1 >/dev/null); code=$?
[ $code -eq 2 ] && [[ $err == "error: --out '/proc/nope/x': cannot create folder ("* ]] &&
  passes=$((passes + 1)) || fail "--out /proc/nope/x -> $code $err"
# --size is checked against render.width and render.height, the one declaration of its range
expect_bad "render.width: 9000 is out of range [16, 4096]" --size 9000x100
expect_bad "render.height: 8 is out of range [16, 4096]" --size 640x8

# an empty --out, and a folder that is not writable (on a read-only file system, or as a user
# without write permission; root may write anywhere, so that case is skipped for root)
err=$("$prog" --quiet --simtime 1s --out "" 2>&1 >/dev/null); code=$?
[ $code -eq 2 ] && [[ $err == error:*--out* ]] && passes=$((passes + 1)) || fail "--out '' -> $code $err"
if [ "$(id -u)" -ne 0 ]; then
  mkdir -p "$scratch/locked" && chmod a-w "$scratch/locked"
  err=$("$prog" --quiet --simtime 1s --out "$scratch/locked/run" 2>&1 >/dev/null); code=$?
  [ $code -eq 2 ] && [[ $err == error:*locked*writable* ]] && passes=$((passes + 1)) || fail "--out unwritable -> $code $err"
  [ ! -e "$scratch/locked/run" ] && passes=$((passes + 1)) || fail "--out unwritable left output"
  chmod u+w "$scratch/locked"
fi

# --params lists the body's, the controller's, the world's and the experiment's parameters
list=$("$prog" --params)
for key in crawler.power brain.homeokinesis.epsC brain.homeokinesis.c0 world.timestep experiment.control_interval noise.strength render.width camera.mode; do
  grep -q "^$key = " <<<"$list" && passes=$((passes + 1)) || fail "--params lacks $key"
done
grep -q "^world.step = " <<<"$list" && fail "--params lists the renamed world.step" || passes=$((passes + 1))

# a good run, into a folder whose name has spaces, quotes, $ and ;
out="$scratch/run with 'quotes' \$HOME; and more"
"$prog" --quiet --simtime 3s --seed 7 --out "$out"; code=$?
if [ $code -ne 0 ]; then fail "good run -> exit $code"; else
  for f in series.csv summary.json plot.gp; do
    [ -s "$out/$f" ] && passes=$((passes + 1)) || fail "good run wrote no $f"
  done
  [ "$(ls "$out" | grep -c '\.part$')" -eq 0 ] && passes=$((passes + 1)) || fail "a .part file was left"
  grep -q '"status": "ok"' "$out/summary.json" && passes=$((passes + 1)) || fail "summary status not ok"
  grep -q '"seed": 7' "$out/summary.json" && passes=$((passes + 1)) || fail "summary lacks the seed"
  header=$(head -1 "$out/series.csv")
  [[ $header == t,x_* ]] && passes=$((passes + 1)) || fail "series header: $header"
  rows=$(($(wc -l < "$out/series.csv") - 1))
  # 3 s at the default 0.05 s interval, plus the first row
  [ $rows -ge 60 ] && [ $rows -le 62 ] && passes=$((passes + 1)) || fail "series has $rows rows"
fi
[ ! -e "$scratch/run with 'quotes' " ] && [ ! -e "$HOME; and more" ] && passes=$((passes + 1)) || fail "a path was split"

# frames into such a folder: a short run at a tiny size, every frame written, no .part left
fout="$scratch/frames 'q' \$x; y"
"$prog" --quiet --simtime 0.3s --fps 10 --size 64x48 --frames --no-plots --out "$fout"; code=$?
[ $code -eq 0 ] && passes=$((passes + 1)) || fail "frames run -> exit $code"
[ "$(ls "$fout/frames" 2>/dev/null | grep -c '^frame_.*\.png$')" -ge 3 ] && passes=$((passes + 1)) || fail "frames not written"
[ "$(find "$fout" -name '*.part*' | wc -l)" -eq 0 ] && passes=$((passes + 1)) || fail "frames run left a .part file"

# the same seed twice gives the same series, another seed a different one
"$prog" --quiet --simtime 3s --seed 7 --out "$scratch/again" --no-plots
cmp -s "$out/series.csv" "$scratch/again/series.csv" && passes=$((passes + 1)) || fail "same seed, different series"
"$prog" --quiet --simtime 3s --seed 8 --out "$scratch/other" --no-plots
cmp -s "$out/series.csv" "$scratch/other/series.csv" && fail "other seed, same series" || passes=$((passes + 1))

# a blow-up: exit 3, a message with the time and the body, the summary written
err=$("$prog" --quiet --simtime 5s --out "$scratch/boom" --set world.max_speed=0.01 --set crawler.power=50 \
      --set brain.kind=sine 2>&1 >/dev/null); code=$?
[ $code -eq 3 ] && passes=$((passes + 1)) || fail "blow-up -> exit $code ($err)"
[[ $err == error:*crawler.segment* ]] && passes=$((passes + 1)) || fail "blow-up message: $err"
grep -q '"status": "diverged"' "$scratch/boom/summary.json" 2>/dev/null && passes=$((passes + 1)) || fail "blow-up summary"
[ -s "$scratch/boom/series.csv" ] && passes=$((passes + 1)) || fail "blow-up series"

echo "command line: $passes passed, $failures failed"
[ $failures -eq 0 ]

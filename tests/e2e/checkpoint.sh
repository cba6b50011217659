#!/usr/bin/env bash
# Checkpoints, resuming, interruption and blow-ups, seen from outside:
# - a run resumed from its checkpoint at 5 s writes, row for row and byte for byte, the series
#   of the uninterrupted run after 5 s; so does every program, and the snake with every kind;
# - a bad checkpoint (missing, truncated, garbage, another program, other parameters or seed,
#   wrong shapes) gives exit 2, one line "error: ..." and no output;
# - a resumed run writes its series in the format asked for (--series-format csv.gz);
# - SIGTERM ends a long run cleanly: exit 130, status "interrupted", complete series.csv (and a
#   whole series.csv.gz with --series-format csv.gz);
# - absurd servo power blows the world up: exit 3, time and body named, outputs complete;
# - masses and a checkpoint that ODE cannot integrate (it aborted the process) end with exit 2 or
#   3 and one line.
#   checkpoint.sh BIN_DIR SCRATCH_DIR
set -uo pipefail
bin=$(cd "$1" && pwd) scratch=$2
prog=$bin/crawler
rm -rf "$scratch"
mkdir -p "$scratch"
cd "$scratch" || exit 1
failures=0 passes=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }

# complete FOLDER: no .part file, and every row of series.csv has the header's number of fields
complete() {
  local dir=$1
  [ -s "$dir/series.csv" ] || { fail "$dir: no series.csv"; return; }
  [ "$(find "$dir" -name '*.part*' | wc -l)" -eq 0 ] || { fail "$dir: a .part file was left"; return; }
  awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$dir/series.csv" ||
    { fail "$dir: a row of series.csv lacks columns"; return; }
  pass
}

run=(--quiet --seed 7 --no-plots)

# the uninterrupted run, a run that checkpoints at 5 s, and the run resumed from it
"$prog" "${run[@]}" --simtime 10s --out full || fail "full run"
"$prog" "${run[@]}" --simtime 7s --checkpoint-every 5s --out first || fail "checkpointing run"
[ -s first/checkpoint.json ] && pass || fail "no checkpoint.json"
[ "$(find first -name '*.part' | wc -l)" -eq 0 ] && pass || fail "checkpoint left a .part file"
grep -q '"time": 4.99999' first/checkpoint.json && pass || fail "checkpoint not at 5 s"
# checkpointing does not change the run
cmp -s <(head -n "$(wc -l < first/series.csv)" full/series.csv) first/series.csv && pass ||
  fail "the checkpointing run differs from the full run"
# a path with spaces, quotes, $ and ;
cp first/checkpoint.json "cp 'q' \$HOME; x.json"
"$prog" "${run[@]}" --simtime 10s --resume "cp 'q' \$HOME; x.json" --out resumed; code=$?
[ $code -eq 0 ] && pass || fail "resumed run -> exit $code"
first_row=$(sed -n 2p resumed/series.csv)
[[ $first_row == 5,* ]] && pass || fail "resumed series starts at ${first_row%%,*}, not 5"
line=$(grep -n -F -x -- "$first_row" full/series.csv | cut -d: -f1)
if [ -n "$line" ] && cmp -s <(tail -n +"$line" full/series.csv) <(tail -n +2 resumed/series.csv); then pass
else fail "the resumed series differs from the full run after 5 s"; fi
[ "$(wc -l < resumed/series.csv)" -gt 50 ] && pass || fail "resumed series too short"
grep -q '"resumed"' resumed/summary.json && pass || fail "summary does not say resumed"
# resumed with --series-format csv.gz: the same rows, gzip-compressed, and no series.csv
"$prog" "${run[@]}" --simtime 10s --resume first/checkpoint.json --series-format csv.gz --out resumed_gz; code=$?
[ $code -eq 0 ] && [ ! -e resumed_gz/series.csv ] && pass || fail "resumed csv.gz run -> exit $code"
zcat resumed_gz/series.csv.gz 2>/dev/null | cmp -s - resumed/series.csv && pass ||
  fail "the resumed series.csv.gz differs from the resumed series.csv"

# every bundled program, and the snake program with every snake kind, resumes bit for bit: a run
# straight to 6 s, and a run to 3 s that checkpoints there, then resumed to 6 s, write the same
# rows (one every control step) from 3 s on, byte for byte. A program with no world (one_dim)
# writes no checkpoint and is left out; a program this list lacks fails
same_after_resume() {
  local name=$1 program=$2; shift 2
  local dir=every/$name opts=("${run[@]}" --record-interval 0 "$@")
  mkdir -p "$dir"
  "$bin/$program" "${opts[@]}" --simtime 6s --out "$dir/full" >/dev/null 2>"$dir/full.err" ||
    { fail "$name: the full run failed: $(cat "$dir/full.err")"; return; }
  "$bin/$program" "${opts[@]}" --simtime 3s --checkpoint-every 3s --out "$dir/first" >/dev/null 2>"$dir/first.err" ||
    { fail "$name: the checkpointing run failed: $(cat "$dir/first.err")"; return; }
  "$bin/$program" "${opts[@]}" --simtime 6s --resume "$dir/first/checkpoint.json" --out "$dir/resumed" >/dev/null 2>"$dir/resumed.err" ||
    { fail "$name: the resumed run failed: $(cat "$dir/resumed.err")"; return; }
  local first_row line rows differ
  first_row=$(sed -n 2p "$dir/resumed/series.csv")
  line=$(grep -n -F -x -- "$first_row" "$dir/full/series.csv" | cut -d: -f1)
  rows=$(($(wc -l < "$dir/resumed/series.csv") - 1))
  if [ -z "$line" ]; then fail "$name: the resumed run's first row (t = ${first_row%%,*}) is not the full run's"; return; fi
  differ=$(diff <(tail -n +"$line" "$dir/full/series.csv") <(tail -n +2 "$dir/resumed/series.csv") | grep -c '^>')
  [ "$differ" -eq 0 ] && [ "$rows" -gt 50 ] && pass ||
    fail "$name: $differ of the resumed run's $rows rows differ from the full run's"
}
kinds=$("$bin/snake" --params | sed -n 's/^snake\.kind = .*, range \([a-z0-9|]*\), unit.*/\1/p' | tr '|' ' ')
[ "$(wc -w <<<"$kinds")" -ge 5 ] && pass || fail "snake --params lists the kinds '$kinds'"
covered=" one_dim "
for program in crawler dog_barriers hippodog hexapod long_snake sphere stamper wheeled; do
  same_after_resume "$program" "$program"
  covered+="$program "
done
for kind in $kinds; do same_after_resume "snake_$kind" snake --set "snake.kind=$kind"; done
covered+="snake "
for exe in "$bin"/*; do
  program=$(basename "$exe")
  case $program in playful*) continue ;; esac
  [[ $covered == *" $program "* ]] || fail "$program: not among the programs resumed bit for bit"
done

# bad checkpoints: exit 2, one line naming the problem, no output
expect_bad() {
  local needle=$1; shift
  rm -rf bad
  local err code
  err=$("$prog" "${run[@]}" --simtime 10s --out bad "$@" 2>&1 >/dev/null); code=$?
  if [ $code -ne 2 ]; then fail "$* -> exit $code, expected 2 ($err)"; return; fi
  if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then fail "$* -> not one line: $err"; return; fi
  case "$err" in error:*"$needle"*) ;; *) fail "$* -> '$err' does not name '$needle'"; return ;; esac
  [ -e bad ] && { fail "$* -> left output behind"; return; }
  pass
}
cp=first/checkpoint.json
head -c 2000 $cp > truncated.json
echo 'not json at all' > garbage.json
: > empty.json
sed 's/"program": "crawler"/"program": "snake"/' $cp > other_program.json
sed '0,/"servo_targets": \[/s//"servo_targets": [ 0.5,/' $cp > extra_servo.json
sed 's/"crawler\.hinge0"/"crawler.hingeX"/g' $cp > other_sensors.json
sed '0,/"position": \[/s//"position": [ "x",/' $cp > bad_position.json
sed '0,/"quaternion": \[/s//"quaternion": [ 0.5,/' $cp > long_quaternion.json
sed 's/"x_buffer"/"x_bufer"/' $cp > bad_controller.json
expect_bad "no-such.json" --resume no-such.json
expect_bad "is not a file" --resume first
expect_bad "truncated" --resume truncated.json
expect_bad "garbage" --resume garbage.json
expect_bad "empty" --resume empty.json
expect_bad "snake" --resume other_program.json
expect_bad "servo" --resume extra_servo.json
expect_bad "sensors" --resume other_sensors.json
expect_bad "position" --resume bad_position.json
expect_bad "quaternion' does not have 4 numbers" --resume long_quaternion.json
expect_bad "x_buffer" --resume bad_controller.json
expect_bad "world.gravity" --resume $cp --set world.gravity=9
expect_bad "seed" --resume $cp --seed 8
expect_bad "--checkpoint-every" --checkpoint-every 0s
expect_bad "--checkpoint-every" --checkpoint-every soon

# SIGTERM during a long run
"$prog" --quiet --seed 1 --no-plots --simtime 1h --checkpoint-every 1h --out long & pid=$!
for _ in $(seq 1 300); do [ -e long/series.csv.part ] && break; sleep 0.1; done
sleep 1
kill -TERM $pid
wait $pid; code=$?
[ $code -eq 130 ] && pass || fail "SIGTERM -> exit $code, expected 130"
grep -q '"status": "interrupted"' long/summary.json 2>/dev/null && pass || fail "summary status not interrupted"
complete long
[ "$(wc -l < long/series.csv)" -gt 2 ] && pass || fail "interrupted series has no rows"
# SIGTERM during a csv.gz run: the stream is ended, a whole gzip file, no .part
"$prog" --quiet --seed 1 --no-plots --simtime 1h --series-format csv.gz --out long_gz & pid=$!
for _ in $(seq 1 300); do [ -e long_gz/series.csv.gz.part ] && break; sleep 0.1; done
sleep 1
kill -TERM $pid
wait $pid; code=$?
[ $code -eq 130 ] && pass || fail "SIGTERM (csv.gz) -> exit $code, expected 130"
[ -z "$(find long_gz -name '*.part')" ] && gzip -t long_gz/series.csv.gz 2>/dev/null && pass ||
  fail "interrupted csv.gz run: series.csv.gz missing, damaged or left as .part"
[ "$(zcat long_gz/series.csv.gz | wc -l)" -gt 2 ] && pass || fail "interrupted series.csv.gz has no rows"
# a burst of SIGTERMs (a batch system signals every process of the job, and a runner forwards
# the same signal): the later ones, which come while the outputs are written, do not stop them
# being written. One that comes after, once the handlers are given back on the way out, may
# still end the process by the signal (143) rather than with 130: the summary is there either way
"$prog" --quiet --seed 1 --simtime 1h --out burst & pid=$!
for _ in $(seq 1 300); do [ -e burst/series.csv.part ] && break; sleep 0.1; done
sleep 1
for _ in $(seq 1 400); do kill -TERM $pid 2>/dev/null || break; sleep 0.005; done
wait $pid; code=$?
[ $code -eq 130 ] || [ $code -eq 143 ] && pass || fail "a burst of SIGTERMs -> exit $code, expected 130 or 143"
grep -q '"status": "interrupted"' burst/summary.json 2>/dev/null && pass ||
  fail "a burst of SIGTERMs: no summary with status interrupted"
[ -s burst/series.csv ] && [ ! -e burst/series.csv.part ] && pass ||
  fail "a burst of SIGTERMs: series.csv not finished"
# the interrupted run saved where it stopped, and that checkpoint can be resumed
[ -s long/checkpoint.json ] && pass || fail "the interrupted run wrote no checkpoint"
# (to one second past it: a --simtime below the checkpoint's time is exit 2)
saved_s=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["world"]["time"] + 1)' long/checkpoint.json)
"$prog" --quiet --seed 1 --no-plots --simtime "$saved_s" --resume long/checkpoint.json --out long_resumed && pass ||
  fail "the interrupted run's checkpoint does not resume"

# absurd servo power on tiny segments: the world blows up within the first second
err=$("$prog" --quiet --no-plots --simtime 20s --out boom --set brain.kind=sine --set crawler.power=1e4 \
      --set crawler.mass=0.001 --set crawler.radius=0.001 2>&1 >/dev/null); code=$?
[ $code -eq 3 ] && pass || fail "absurd power -> exit $code ($err)"
[[ $err == error:*crawler.segment*"t = "* ]] && pass || fail "absurd power message: $err"
grep -q '"status": "diverged"' boom/summary.json 2>/dev/null && pass || fail "absurd power summary"
complete boom

# values ODE cannot integrate, which stopped the process inside ODE (SIGABRT, exit 134, only
# series.csv.part left): a range that excludes them (exit 2, one line naming the value, no
# output), or a divergence (exit 3, one line, summary.json with status diverged, outputs complete)
expect_stopped() {
  local name=$1 needle=$2; shift 2
  rm -rf "$name"
  local err code
  err=$("$prog" "${run[@]}" --simtime 10s --out "$name" "$@" 2>&1 >/dev/null); code=$?
  if [ "$(printf '%s\n' "$err" | grep -c '^error:')" -ne 1 ]; then fail "$* -> exit $code, not one error line: $err"; return; fi
  case $code in
    2) [[ $err == error:*"$needle"* ]] || { fail "$* -> '$err' does not name '$needle'"; return; }
       [ -e "$name" ] && { fail "$* -> exit 2 left output behind"; return; }
       pass ;;
    3) grep -q '"status": "diverged"' "$name/summary.json" 2>/dev/null || { fail "$* -> exit 3 without a diverged summary"; return; }
       complete "$name" ;;
    *) fail "$* -> exit $code, expected 2 or 3 ($err)" ;;
  esac
}
expect_stopped microgram crawler.mass --set world.stepper=step --set crawler.mass=1e-9
expect_stopped picogram crawler.mass --set world.stepper=step --set crawler.mass=1e-12
# a checkpoint edited to put a body at 1e308 m
sed '/"position": \[/{n;s/^\( *\)[^,]*,/\11e308,/;:a;n;ba}' $cp > far_away.json
grep -q '^ *1e308,$' far_away.json && pass || fail "far_away.json: the edit did not take"
expect_stopped far_away 1e+308 --resume far_away.json

echo "checkpoint: $passes passed, $failures failed"
[ $failures -eq 0 ]

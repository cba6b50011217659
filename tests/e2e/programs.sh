#!/usr/bin/env bash
# The experiment programs, each seen from outside: a short quiet run exits 0 and writes a
# series.csv whose rows all have the header's column count and a summary.json with status ok
# and the standard metrics; --params lists the body's, the controller's and the arena's
# parameters; a bad --set exits 2; --series-format csv.gz writes the same series gzip-compressed.
#   programs.sh BIN_DIR SCRATCH_DIR
set -uo pipefail
bin=$1 scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
failures=0 passes=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }

# check_csv FILE: a header and at least two rows, every row with the header's column count
check_csv() {
  awk -F, 'NR == 1 { n = NF; next } NF != n { bad = 1 } END { exit (bad || NR < 3 || n < 2) }' "$1"
}

# check_summary FILE KEYS...: status "ok" and every key present under "metrics" (plain grep:
# a minimal Debian has no JSON tool; summary.json is written two-space indented, one key a line)
check_summary() {
  local file=$1; shift
  grep -q '^  "status": "ok",$' "$file" || { echo "status not ok in $file"; return 1; }
  local block
  block=$(sed -n '/^  "metrics": {$/,/^  },\{0,1\}$/p' "$file")
  for key in "$@"; do
    grep -q "^    \"$key\": " <<<"$block" || { echo "metric $key missing in $file"; return 1; }
  done
}

# check_program NAME BODY_PREFIX METRICS... [-- EXTRA_ARGS...]: the checks above for one program
check_program() {
  local name=$1 body=$2; shift 2
  local metrics=() extra=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do metrics+=("$1"); shift; done
  [ $# -gt 0 ] && { shift; extra=("$@"); }
  local prog=$bin/$name out=$scratch/$name
  if [ ! -x "$prog" ]; then fail "$name: $prog not built"; return; fi

  # a short run
  local code
  "$prog" --quiet --simtime 5s --seed 3 --out "$out" "${extra[@]}" >"$scratch/$name.log" 2>&1
  code=$?
  if [ $code -ne 0 ]; then fail "$name: exit $code ($(tail -n 3 "$scratch/$name.log"))"; else pass; fi
  if [ -s "$scratch/$name.log" ]; then fail "$name: --quiet printed: $(head -n 2 "$scratch/$name.log")"; else pass; fi
  if check_csv "$out/series.csv"; then pass; else fail "$name: series.csv malformed or missing"; fi
  if check_summary "$out/summary.json" "${metrics[@]}"; then pass; else fail "$name: summary.json"; fi
  # the modes observer's windows, on by default
  if head -n 1 "$out/modes.csv" 2>/dev/null | grep -q '^start_s,label,activity,'; then pass; else
    fail "$name: modes.csv missing or without its header"
  fi
  # the four plots, when gnuplot is there, and remade the same from series.csv alone
  if command -v gnuplot >/dev/null 2>&1; then
    local f missing=""
    for f in sensors motors learning track; do [ -s "$out/$f.png" ] || missing+=" $f.png"; done
    if [ -z "$missing" ]; then pass; else fail "$name: no$missing"; fi
    local before after
    before=$(cd "$out" && md5sum sensors.png motors.png learning.png track.png)
    rm -f "$out"/*.png "$out/plot.gp"
    "$bin/playful-plot" "$out" >/dev/null 2>&1
    after=$(cd "$out" && md5sum sensors.png motors.png learning.png track.png 2>/dev/null)
    if [ "$before" = "$after" ]; then pass; else fail "$name: playful-plot drew other plots"; fi
  fi

  # the parameter listing names the body's, the controller's and the arena's parameters
  local listing
  listing=$("$prog" --params "${extra[@]}" 2>&1)
  for prefix in "$body." brain.homeokinesis. brain.dep. arena. world.; do
    if grep -q "^ *$prefix" <<<"$listing"; then pass; else fail "$name: --params lists no $prefix*"; fi
  done

  # a bad --set: exit 2, nothing written
  rm -rf "$scratch/bad"
  "$prog" --quiet --simtime 1s --out "$scratch/bad" --set "$body.nosuch=1" >/dev/null 2>&1
  code=$?
  if [ $code -eq 2 ] && [ ! -e "$scratch/bad" ]; then pass; else fail "$name: bad --set -> exit $code"; fi
  "$prog" --quiet --simtime 1s --out "$scratch/bad" --set "brain.homeokinesis.epsC=-1" >/dev/null 2>&1
  code=$?
  if [ $code -eq 2 ]; then pass; else fail "$name: brain.homeokinesis.epsC=-1 -> exit $code"; fi
}

standard="left_rest_s mean_tle_last_min mean_model_error_last_min path_length_m mean_speed_mps modes"
barrier="barrier_crossed_s final_ring max_ring falls"

# shellcheck disable=SC2086
check_program dog_barriers dog $standard $barrier
check_program hippodog dog $standard $barrier
for kind in planar servo3d flatfoot hurling; do
  check_program snake snake $standard -- --set snake.kind=$kind
done
check_program sphere sphere $standard
check_program wheeled wheeled $standard
check_program stamper stamper $standard
check_program long_snake snake $standard
check_program hexapod hexapod $standard

# modes.csv: a row per window of modes.window, every row the header's width; the stamper's rocks
# and stamps nested under metrics.modes; the old legged.* and rocking.* keys name their new place
out=$scratch/modes
"$bin/stamper" --quiet --simtime 10s --seed 3 --out "$out" --set modes.window=2 >/dev/null 2>&1
if check_csv "$out/modes.csv" && [ "$(wc -l <"$out/modes.csv")" -eq 6 ]; then pass; else
  fail "modes.csv of 10 s in windows of 2 s: $(wc -l <"$out/modes.csv" 2>/dev/null) lines"
fi
for key in rocks_per_min stamps_per_min first_stamp_s switches_per_min; do
  if grep -q "^      \"$key\": " "$out/summary.json"; then pass; else fail "metrics.modes.$key missing"; fi
done
msg=$("$bin/dog_barriers" --quiet --simtime 1s --out "$scratch/bad" --set legged.rear_min=1 2>&1)
if grep -q "legged.rear_min: renamed to modes.legged.rear_min" <<<"$msg"; then pass; else
  fail "legged.rear_min: $msg"
fi

# the barrier arena's lists: five barriers from the command line give five crossing times and six
# rings in summary.json; the old per-barrier keys name the list that replaced them, and lists of
# different lengths are refused
# array_length FILE KEY: the number of entries of the array KEY in FILE (one entry a line)
array_length() {
  awk -v key="\"$2\": [" 'index($0, key) { inside = 1; if ($0 ~ /\[\]/) exit; next }
    inside && /^ *\]/ { exit } inside { n++ } END { print n + 0 }' "$1"
}
five=(--set arena.barrier_positions=2.1,3.1,4.1,5.1,6.1 --set arena.barrier_heights=0.06,0.13,0.21,0.28,0.36)
"$bin/dog_barriers" --quiet --no-plots --simtime 2s --seed 3 --out "$scratch/dog5" "${five[@]}" >"$scratch/dog5.log" 2>&1
code=$?
if [ $code -eq 0 ] && check_summary "$scratch/dog5/summary.json" barrier_crossed_s time_in_ring_s; then pass
else fail "dog_barriers with 5 barriers: exit $code ($(tail -n 2 "$scratch/dog5.log"))"; fi
n_crossed=$(array_length "$scratch/dog5/summary.json" barrier_crossed_s)
n_rings=$(array_length "$scratch/dog5/summary.json" time_in_ring_s)
if [ "$n_crossed" = 5 ] && [ "$n_rings" = 6 ]; then pass
else fail "5 barriers: $n_crossed barrier_crossed_s and $n_rings time_in_ring_s entries, expected 5 and 6"; fi
n_default=$(array_length "$scratch/dog_barriers/summary.json" barrier_crossed_s)
if [ "$n_default" = 3 ]; then pass; else fail "default arena: $n_default barrier_crossed_s entries"; fi
err=$("$bin/dog_barriers" --quiet --simtime 1s --out "$scratch/bad" --set arena.barrier2_height=0.3 2>&1 >/dev/null)
code=$?
if [ $code -eq 2 ] && [ "$err" = "error: arena.barrier2_height: renamed to arena.barrier_heights" ]; then pass
else fail "arena.barrier2_height -> $code $err"; fi
rm -rf "$scratch/bad"
err=$("$bin/dog_barriers" --quiet --simtime 1s --out "$scratch/bad" --set arena.barrier_positions=2.1,4.1 2>&1 >/dev/null)
code=$?
if [ $code -eq 2 ] && [[ $err == error:*arena.barrier_heights*"3 heights for 2 barriers"* ]]; then pass
else fail "2 positions, 3 heights -> $code $err"; fi

# the snake kinds really differ: the hurling snake has 2 motors, the 3D snake 18 (y_* columns)
motors() { head -n 1 "$1" | tr , '\n' | grep -c '^y_'; }
m_hurl=$(motors "$scratch/snake/series.csv")
"$bin/snake" --quiet --simtime 1s --out "$scratch/snake3d" --set snake.kind=servo3d >/dev/null 2>&1
m_3d=$(motors "$scratch/snake3d/series.csv")
if [ "$m_hurl" = 2 ] && [ "$m_3d" = 18 ]; then pass; else fail "snake motors: hurling $m_hurl, servo3d $m_3d"; fi
# the long snake: 25 motors and 25 sensors (x_* columns)
sensors() { head -n 1 "$1" | tr , '\n' | grep -c '^x_'; }
m_long=$(motors "$scratch/long_snake/series.csv")
n_long=$(sensors "$scratch/long_snake/series.csv")
if [ "$m_long" = 25 ] && [ "$n_long" = 25 ]; then pass; else fail "long_snake: $n_long sensors, $m_long motors"; fi
# a bad snake kind names the word
err=$("$bin/snake" --quiet --simtime 1s --out "$scratch/bad" --set snake.kind=worm 2>&1 >/dev/null)
code=$?
if [ $code -eq 2 ] && [[ $err == error:*worm* ]]; then pass; else fail "snake.kind=worm -> $code $err"; fi

# one_dim has no body or arena: a run and its outputs
"$bin/one_dim" --quiet --simtime 50s --out "$scratch/one_dim" >/dev/null 2>&1
code=$?
if [ $code -eq 0 ] && check_csv "$scratch/one_dim/series.csv" &&
   check_summary "$scratch/one_dim/summary.json" mean_tle_last_min mean_model_error_last_min; then pass
else fail "one_dim: exit $code or bad outputs"; fi

# --series-format csv.gz: series.csv.gz and no series.csv, which decompressed is byte for byte the
# series.csv of the same run (dog_barriers and one_dim as run above: the recorder and the table)
check_gzip() {
  local name=$1 csv=$2; shift 2
  local out=$scratch/${name}_gz code
  "$bin/$name" "$@" --series-format csv.gz --out "$out" >"$out.log" 2>&1
  code=$?
  if [ $code -ne 0 ]; then fail "$name csv.gz: exit $code ($(tail -n 2 "$out.log"))"; return; fi
  if [ -s "$out/series.csv.gz" ] && [ ! -e "$out/series.csv" ] &&
     [ -z "$(find "$out" -name '*.part')" ]; then pass
  else fail "$name csv.gz: $(ls "$out" | tr '\n' ' ') instead of series.csv.gz alone"; fi
  if zcat "$out/series.csv.gz" | cmp -s - "$csv"; then pass
  else fail "$name csv.gz: zcat series.csv.gz differs from the csv run's series.csv"; fi
  if grep -q '^    "series_format": "csv.gz",$' "$out/summary.json"; then pass
  else fail "$name csv.gz: summary.json options lack series_format csv.gz"; fi
  # the plots drawn from the compressed series are the csv run's, and playful-plot remakes them
  # from series.csv.gz alone
  if command -v gnuplot >/dev/null 2>&1; then
    local pngs csv_dir
    csv_dir=$(dirname "$csv")
    pngs=$(cd "$csv_dir" && ls -- *.png)
    if [ -n "$pngs" ] && [ "$(cd "$out" && md5sum $pngs 2>&1)" = "$(cd "$csv_dir" && md5sum $pngs)" ]; then
      pass
    else fail "$name csv.gz: plots differ from the csv run's ($pngs)"; fi
    rm -f "$out"/*.png
    "$bin/playful-plot" "$out" >/dev/null 2>&1
    if [ "$(cd "$out" && md5sum $pngs 2>&1)" = "$(cd "$csv_dir" && md5sum $pngs)" ]; then pass
    else fail "$name csv.gz: playful-plot remade other plots from series.csv.gz"; fi
  fi
}
check_gzip dog_barriers "$scratch/dog_barriers/series.csv" --quiet --simtime 5s --seed 3
check_gzip one_dim "$scratch/one_dim/series.csv" --quiet --simtime 50s
if grep -q '^    "series_format": "csv",$' "$scratch/dog_barriers/summary.json"; then pass
else fail "summary.json options lack series_format csv"; fi

echo "programs: $passes passed, $failures failed"
[ $failures -eq 0 ]

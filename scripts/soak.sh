#!/usr/bin/env bash
# A long headless run that checks the program stays healthy: memory flat (VmRSS sampled from
# /proc every few seconds; the peak up to 1 h of simulated time is compared with the peak at
# the end), no NaN or Inf in series.csv, and complete outputs (exit 0, summary status "ok",
# series.csv with the expected number of rows).
#   scripts/soak.sh                       build/bin/dog_barriers --simtime 6h (crawler if missing)
#   scripts/soak.sh PROGRAM [ARGS...]     any program and arguments (add --simtime)
# Environment: SOAK_OUT (output folder, default build/soak), SOAK_EVERY (sample period, s, 2).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${SOAK_OUT:-$root/build/soak}
every=${SOAK_EVERY:-2}

# the program and its arguments
if [ $# -gt 0 ]; then
  cmd=("$@")
elif [ -x "$root/build/bin/dog_barriers" ]; then
  cmd=("$root/build/bin/dog_barriers" --simtime 6h)
else
  echo "soak: build/bin/dog_barriers not found, soaking the crawler instead"
  cmd=("$root/build/bin/crawler" --simtime 6h)
fi
[ -x "${cmd[0]}" ] || { echo "error: program '${cmd[0]}' not found or not executable (build first)" >&2; exit 2; }
rm -rf "$out"
samples=$out.rss.csv

# the run, sampled: wall s, simulated s (from the last complete row written), VmRSS kB
start=$(date +%s.%N)
"${cmd[@]}" --quiet --no-plots --out "$out" &
pid=$!
echo "wall_s,sim_s,rss_kb" > "$samples"
while kill -0 $pid 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ { print $2 }' /proc/$pid/status 2>/dev/null)
  sim=$(tail -c 8192 "$out/series.csv.part" 2>/dev/null | tail -n 2 | head -n 1 | cut -d, -f1)
  [[ $sim =~ ^[0-9.e+-]+$ ]] || sim=0
  [ -n "$rss" ] && echo "$(echo "$(date +%s.%N) - $start" | bc),$sim,$rss" >> "$samples"
  sleep "$every"
done
wait $pid
code=$?
wall=$(echo "$(date +%s.%N) - $start" | bc)

# the checks
failures=0
fail() { echo "soak: FAIL: $*"; failures=$((failures + 1)); }
[ $code -eq 0 ] || fail "exit code $code"
grep -q '"status": "ok"' "$out/summary.json" 2>/dev/null || fail "summary status is not ok"
[ -e "$out/series.csv" ] || fail "no series.csv"
[ "$(find "$out" -name '*.part*' | wc -l)" -eq 0 ] || fail "a .part file was left"
if awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i ~ /[nN][aA][nN]|[iI][nN][fF]/) { bad = 1; exit } } END { exit !bad }' \
    "$out/series.csv" 2>/dev/null; then
  fail "series.csv has NaN or Inf"
fi
simulated=$(awk -F': ' '/"simulated_s"/ { gsub(/,/, "", $2); print $2; exit }' "$out/summary.json" 2>/dev/null)
interval=$(awk -F': ' '/"record_interval"/ { gsub(/,/, "", $2); print $2; exit }' "$out/summary.json" 2>/dev/null)
rows=$(($(wc -l < "$out/series.csv" 2>/dev/null || echo 1) - 1))
if [ -n "$simulated" ] && [ -n "$interval" ] && [ "$(echo "$interval > 0" | bc)" -eq 1 ]; then
  expected=$(echo "$simulated / $interval + 1" | bc)
  [ $((rows - expected)) -le 2 ] && [ $((expected - rows)) -le 2 ] || fail "series.csv has $rows rows, expected about $expected"
fi

# memory: the peak up to 1 h of simulated time against the peak over the whole run
peak_1h=$(awk -F, 'NR > 1 && $2 <= 3600 && $3 > m { m = $3 } END { print m + 0 }' "$samples")
peak_end=$(awk -F, 'NR > 1 && $3 > m { m = $3 } END { print m + 0 }' "$samples")
last=$(tail -n 1 "$samples" | cut -d, -f3)
# flat: the whole run's peak at most 10 % + 8 MB above the first hour's
if [ "$peak_1h" -gt 0 ] && [ "$peak_end" -gt $((peak_1h + peak_1h / 10 + 8192)) ]; then
  fail "memory grew: peak $peak_1h kB up to 1 h, $peak_end kB at the end"
fi
printf 'soak: %s\n' "${cmd[*]}"
printf 'soak: wall %.0f s, simulated %s s, %s rows, exit %s\n' "$wall" "${simulated:-?}" "$rows" "$code"
printf 'soak: VmRSS peak %s kB up to 1 h simulated, %s kB over the run, %s kB at the last sample (%s samples in %s)\n' \
  "$peak_1h" "$peak_end" "${last:-?}" "$(($(wc -l < "$samples") - 1))" "$samples"
[ $failures -eq 0 ] && echo "soak: ok" || echo "soak: $failures failures"
[ $failures -eq 0 ]

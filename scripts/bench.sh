#!/usr/bin/env bash
# Builds playful (Release), runs the Google Benchmark programs and one whole headless dog_barriers
# run of 10 simulated minutes, and prints one table: per item the median time, the x-real-time
# factor where it applies, and the ratios full loop / bare ODE and controller / physics (the dog's,
# and the long snake's brain over its whole control step).
# Usage: scripts/bench.sh [build folder]   (default build/)
# A second table times the whole process of dog_barriers with its default flags (the plots
# drawn) and with --no-plots, in alternating pairs, at each length of PLOT_LENGTHS, and gives the
# median of each and of the pairs' ratios: what the plots cost at every run length.
# Environment: MIN_TIME (s per benchmark repetition, default 0.1), REPS (repetitions, default 3),
# PLOT_LENGTHS (default "1m 10m 1h 6h"), PAIRS (pairs per length, default 3),
# SIMTIME (the whole run's simulated time, default 10m), RUN_ARGS (more options for that run, e.g.
# "--set world.quick_iterations=30 --set dog.servo_mode=velocity --set dog.damping_factor=1",
# the earlier setting).
# Times are CPU times (the process's own, so that other load on a shared machine counts less),
# except the rendered frames and the whole run, which are wall times (the renderer's threads).
# The benchmarks' JSON is parsed with awk (one field per line), so nothing beyond bash, awk and
# coreutils is needed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
min_time=${MIN_TIME:-0.1}
reps=${REPS:-3}
simtime=${SIMTIME:-10m}
plot_lengths=${PLOT_LENGTHS:-1m 10m 1h 6h}
pairs=${PAIRS:-3}
read -r -a run_args <<<"${RUN_ARGS:-}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$root/scripts/build.sh" "$build" >/dev/null

# runs one benchmark program with a filter; appends "name<TAB>cpu<TAB>real<TAB>unit" of the medians
bench() {
  local program=$1 filter=$2
  "$build/benchmarks/$program" --benchmark_filter="$filter" --benchmark_min_time="$min_time" \
    --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_format=json >"$work/$program.json" 2>/dev/null
  awk '
    /"name":/ { gsub(/.*"name": "|",?$/, ""); name = $0 }
    /"aggregate_name":/ { gsub(/.*"aggregate_name": "|",?$/, ""); agg = $0 }
    /"cpu_time":/ { gsub(/.*: |,/, ""); cpu = $0 }
    /"real_time":/ { gsub(/.*: |,/, ""); real = $0 }
    /"time_unit":/ {
      gsub(/.*: "|",?$/, ""); unit = $0
      if (agg == "median") { sub(/_median$/, "", name); printf "%s\t%s\t%s\t%s\n", name, cpu, real, unit }
      agg = ""
    }' "$work/$program.json" >>"$work/results.tsv"
}

: >"$work/results.tsv"
bench bench_controller 'BM_HomeokinesisStep/'
bench bench_bodies '.'
bench bench_loop 'BM_(BareDogArena|FullControlStep)/quick:(0/iters:30/pid:1|1/iters:30/pid:0|1/iters:10/pid:1)/w10:13$|BM_(BareDogArena|FullControlStep)/quick:1/iters:8/pid:1/w10:10$'
bench bench_loop 'BM_LongSnake'
bench bench_render 'shadows:[01]/msaa:0/ss:1'

# the whole process: 10 simulated minutes headless, wall time from its summary.json
if [ -x /usr/bin/time ]; then
  /usr/bin/time -f '%U %S %M' -o "$work/time.txt" "$build/bin/dog_barriers" --simtime "$simtime" \
    --quiet --no-plots --out "$work/dog" "${run_args[@]}" >/dev/null
else
  TIMEFORMAT='%U %S -'
  { time "$build/bin/dog_barriers" --simtime "$simtime" --quiet --no-plots --out "$work/dog" \
      "${run_args[@]}" >/dev/null; } 2>"$work/time.txt"
fi
summary=$work/dog/summary.json
wall=$(awk -F': ' '/"wall_s"/ { gsub(/,/, "", $2); print $2 }' "$summary")
factor=$(awk -F': ' '/"realtime_factor"/ { gsub(/,/, "", $2); print $2 }' "$summary")
simulated=$(awk -F': ' '/"simulated_s"/ { gsub(/,/, "", $2); print $2 }' "$summary")
read -r user sys rss <"$work/time.txt"

# the table
cpu_model=$(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo)
printf 'machine: %s, %s cores; whole run options: %s\n\n' "$cpu_model" "$(nproc)" "${RUN_ARGS:-(defaults)}"
awk -v wall="$wall" -v factor="$factor" -v simulated="$simulated" -v user="$user" -v sys="$sys" \
    -v rss="$rss" -v simtime="$simtime" '
  BEGIN { FS = "\t" }
  { cpu[$1] = $2; real[$1] = $3; unit[$1] = $4; order[n++] = $1 }
  function us(name) { return unit[name] == "ns" ? cpu[name] / 1000 : unit[name] == "ms" ? cpu[name] * 1000 : cpu[name] }
  function row(item, time, rt) { printf "| %-62s | %12s | %11s |\n", item, time, rt }
  END {
    printf "| %-62s | %12s | %11s |\n", "item", "median", "x real time"
    printf "|%s|%s|%s|\n", "----------------------------------------------------------------", "--------------", "-------------"
    for (i = 0; i < n; ++i) {
      name = order[i]; t = us(name)
      if (name ~ /^BM_HomeokinesisStep/) {
        split(name, p, "/"); row("controller step, learning, n = m = " p[2], sprintf("%.2f us", t), "")
      } else if (name ~ /^BM_RenderDogArena/) {
        ms = unit[name] == "ms" ? real[name] : real[name] / 1000
        split(name, p, "/"); sub("w:", "", p[2]); sub("h:", "", p[3]); sub("shadows:", "", p[4])
        row("frame " p[2] "x" p[3] (p[4] == "1" ? ", shadows" : ", no shadows") " (wall)", sprintf("%.1f ms", ms), "")
      } else if (name ~ /^BM_LongSnake/) {
        what = name ~ /Bare/ ? "bare ODE floor, long snake (1 physics step)" : name ~ /Brain/ ? "controller step, the long snake brain, n = m = 25" : name ~ /\/1$/ ? "full control step, long snake, taught by a coupling (1 physics step)" : "full control step, long snake (1 physics step)"
        sub("/0$", "", name)
        row(what, sprintf("%.1f us", t), name ~ /Brain/ ? "" : sprintf("%.0f", 0.01 / (t * 1e-6)))
        snake[name] = t
      } else if (name ~ /^BM_(BareDogArena|FullControlStep)/) {
        what = name ~ /Bare/ ? "bare ODE floor" : "full control step"
        cfg = name ~ /quick:0/ ? "step pid" : name ~ /iters:30/ ? "quick30 velocity" : name ~ /iters:10/ ? "quick10 pid" : "quick8 sor1 pid"
        row(what ", dog (" cfg ", 2 physics steps)", sprintf("%.1f us", t), sprintf("%.0f", 0.02 / (t * 1e-6)))
        v[(name ~ /Bare/ ? "bare " : "full ") cfg] = t; cfgs[cfg] = 1
      } else {
        split(name, p, "/"); body = p[1]; sub("BM_", "", body); it = p[2]; sub("quick_iterations:", "", it)
        stepper = it == "0" ? "dWorldStep" : "quick " it
        extra = p[3] != "" && p[3] !~ /^sor1/ ? " " p[3] : ""
        if (p[3] == "sor1:1") stepper = stepper ", no over-relaxation"
        row("physics step: " body extra " (" stepper ")", sprintf("%.1f us", t), sprintf("%.0f", 0.01 / (t * 1e-6)))
      }
    }
    c12 = us("BM_HomeokinesisStep/12")
    row("whole run, dog_barriers " simtime " headless (wall)", sprintf("%.2f s", wall), sprintf("%.0f", factor))
    if (user != "") row("whole run, CPU time (user + sys)", sprintf("%.2f s", user + sys), sprintf("%.0f", simulated / (user + sys)))
    if (rss != "" && rss != "-") row("whole run, maximum resident set size", sprintf("%.1f MB", rss / 1024), "")
    if (snake["BM_LongSnakeControlStep"] > 0)
      row("ratio controller / full control step (long snake)", sprintf("%.3f", snake["BM_LongSnakeBrain"] / snake["BM_LongSnakeControlStep"]), "")
    if (snake["BM_LongSnakeControlStep"] > 0 && snake["BM_LongSnakeControlStep/1"] > 0)
      row("ratio taught / plain full control step (long snake)", sprintf("%.3f", snake["BM_LongSnakeControlStep/1"] / snake["BM_LongSnakeControlStep"]), "")
    for (cfg in cfgs) {
      if (v["bare " cfg] > 0) row("ratio full / bare ODE (" cfg ")", sprintf("%.2f", v["full " cfg] / v["bare " cfg]), "")
      if (v["bare " cfg] > 0) row("ratio controller n = m = 12 / physics (" cfg ")", sprintf("%.3f", c12 / v["bare " cfg]), "")
    }
  }' "$work/results.tsv"

# the plots' cost: whole processes with and without them, in alternating pairs
wall_of() {  # wall_of ARGS...: the whole process' wall time in seconds
  local start end
  start=$(date +%s%N)
  "$build/bin/dog_barriers" --quiet --seed 1 "$@" >/dev/null
  end=$(date +%s%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", (b - a) / 1e9 }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
printf '\n| %-10s | %16s | %16s | %14s |\n' "simulated" "with plots (s)" "--no-plots (s)" "ratio"
printf '|%s|%s|%s|%s|\n' "------------" "------------------" "------------------" "----------------"
for length in $plot_lengths; do
  : >"$work/with" && : >"$work/without" && : >"$work/ratio"
  for _ in $(seq "$pairs"); do
    a=$(wall_of --simtime "$length" --out "$work/plots" "${run_args[@]}")
    b=$(wall_of --simtime "$length" --no-plots --out "$work/noplots" "${run_args[@]}")
    echo "$a" >>"$work/with"
    echo "$b" >>"$work/without"
    awk -v a="$a" -v b="$b" 'BEGIN { printf "%.4f\n", a / b }' >>"$work/ratio"
  done
  printf '| %-10s | %16s | %16s | %14s |\n' "$length" "$(median <"$work/with")" \
    "$(median <"$work/without")" "$(median <"$work/ratio")"
done

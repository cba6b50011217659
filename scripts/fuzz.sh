#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/) and runs each for a bounded time on its
# seed corpus in fuzz/corpus/<target>/. New inputs go to a scratch corpus, not into the tree.
#   scripts/fuzz.sh           60 s per target
#   scripts/fuzz.sh SECONDS   that long per target
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
case "$seconds" in '' | *[!0-9]*) echo "error: seconds '$seconds' is not a whole number" >&2; exit 2 ;; esac
cxx=$(command -v clang++-14 || command -v clang++ || true)
cc=$(command -v clang-14 || command -v clang || true)
[ -n "$cxx" ] && [ -n "$cc" ] || { echo "error: clang is needed for fuzzing" >&2; exit 2; }
build=$root/build-fuzz
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
  -DPLAYFUL_FUZZ=ON -DPLAYFUL_BUILD_TESTS=OFF -DPLAYFUL_BUILD_SIMULATIONS=OFF -DPLAYFUL_BUILD_BENCHMARKS=OFF \
  -DPLAYFUL_WITH_EGL=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_params fuzz_restore
status=0
for target in fuzz_params fuzz_restore; do
  work=$build/corpus/$target
  mkdir -p "$work" "$build/artifacts/$target"
  echo "fuzz: $target for $seconds s"
  # -timeout: an input taking more than 10 s counts as a hang; -rss_limit_mb: as a leak
  if ! "$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$build/artifacts/$target/" -print_final_stats=1 "$work" "$root/fuzz/corpus/$target" \
      2>"$build/$target.log"; then
    echo "fuzz: $target FAILED, see $build/$target.log and $build/artifacts/$target/"
    status=1
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^Done ' "$build/$target.log" || true
done
exit $status

#!/usr/bin/env bash
# The tutorial's code never rots: extracts the files that docs/writing-a-simulation.md shows,
# builds them as the outside project the tutorial makes, against the installed package, and runs
# every program. A fenced block is taken when the line before its opening fence is a marker:
#   <!-- file: NAME -->      the block is the file NAME
#   <!-- compiled: NAME -->  the same, for a complete program (a .cpp file)
#   <!-- append: NAME -->    the block is appended to NAME
# Also checks that the tutorial's CMakeLists.txt and main.cpp are, byte for byte, the files of
# examples/my_robot/ (the outside project that e2e.install builds), and that scripts/plot.sh
# remakes a run's plots and rejects bad folders.
#   docs_samples.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 source=$2 scratch=$3
doc=$source/docs/writing-a-simulation.md
rm -rf "$scratch"
mkdir -p "$scratch/project"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# extract the marked blocks into the project folder
awk -v dir="$scratch/project" '
  function fence(line) { return line ~ /^```/ }
  /^<!-- (file|compiled|append): [^ ]+ -->$/ { mode = $2; sub(/:$/, "", mode); name = $3; pending = 1; next }
  pending && fence($0) { pending = 0; inside = 1; path = dir "/" name
                         if (mode != "append") printf "" > path
                         next }
  inside && fence($0) { inside = 0; close(path); count++; next }
  inside { print >> path; next }
  pending && $0 != "" { printf "marker not followed by a fenced block: %s\n", name > "/dev/stderr"; exit 1 }
  END { if (inside) { print "unterminated block" > "/dev/stderr"; exit 1 }
        printf "%d blocks\n", count }
' "$doc"
mapfile -t sources < <(cd "$scratch/project" && ls -- *.cpp)
[ "${#sources[@]}" -ge 3 ] || fail "expected at least 3 programs in the tutorial, found ${#sources[@]}"

# the tutorial shows examples/my_robot word for word
for f in CMakeLists.txt main.cpp; do
  head_part=$scratch/project/$f
  if [ "$f" = CMakeLists.txt ]; then
    # the file as created in the tutorial's step 2, before the appended lines
    head_part=$scratch/first_CMakeLists.txt
    lines=$(wc -l < "$source/examples/my_robot/CMakeLists.txt")
    head -n "$lines" "$scratch/project/CMakeLists.txt" > "$head_part"
  fi
  if ! diff -u "$source/examples/my_robot/$f" "$head_part"; then
    fail "docs/writing-a-simulation.md does not show examples/my_robot/$f as it is"
  fi
done

# build against the installed package, as the tutorial does
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$scratch/project" -B "$scratch/project/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/project/build" -j 2 >/dev/null

# run each program briefly, in the project folder as the tutorial does
cd "$scratch/project"
# every program the tutorial's CMakeLists.txt builds: add_executable(NAME SOURCE)
mapfile -t programs < <(sed -n 's/^add_executable(\([A-Za-z0-9_]*\) \([^ )]*\))$/\1 \2/p' CMakeLists.txt)
[ "${#programs[@]}" -eq "${#sources[@]}" ] || fail "CMakeLists.txt builds ${#programs[@]} programs, the tutorial shows ${#sources[@]} sources"
for entry in "${programs[@]}"; do
  name=${entry%% *} src=${entry#* }
  exe=build/$name
  [ -f "$src" ] || { fail "CMakeLists.txt builds $name from $src, which the tutorial does not show"; continue; }
  [ -x "$exe" ] || { fail "$src did not build $exe"; continue; }
  if grep -qE 'sim::Program|program_main' "$src"; then
    # a program with playful's command line
    # (a body built into its arena or itself stops here: exit 2, naming the two shapes)
    "$exe" --simtime 3s --quiet --frames --fps 1 --size 160x120 --video >/dev/null 2>"$name.err" ||
      { fail "$name exited with $?: $(cat "$name.err")"; continue; }
    ! grep -q 'warning: the start' "$name.err" || fail "$name: $(cat "$name.err")"
    grep -q '"status": "ok"' "out/$name/summary.json" || fail "$name: status not ok"
    [ "$(wc -l < "out/$name/series.csv")" -gt 10 ] || fail "$name: series.csv too short"
    [ -f "out/$name/frames/frame_000000.png" ] || fail "$name: no frames"
    [ -f "out/$name/plot.gp" ] || fail "$name: no plot.gp"
  else
    # a program with its own loop: it must just run
    "$exe" >/dev/null || fail "$name exited with $?"
    [ -n "$(ls "out/$name")" ] || fail "$name: wrote nothing into out/$name"
  fi
done
[ -f out/my_robot/modes.csv ] || fail "my_robot: no modes.csv"
# the outputs the tutorial lists ("ls out/NAME", then "# the names") are those the run wrote
while IFS='|' read -r name listed; do
  got=$(cd "out/$name" && ls | tr '\n' ' ')
  want=$(tr -s ' ' '\n' <<<"$listed" | sort | tr '\n' ' ' | sed 's/^ //')
  got=$(tr ' ' '\n' <<<"$got" | sort | tr '\n' ' ' | sed 's/^ //')
  [ "$got" = "$want" ] || fail "the tutorial lists out/$name as '$want', the run wrote '$got'"
done < <(awk '/^ls out\/[A-Za-z0-9_]+$/ { name = substr($2, 5); next }
              name != "" && /^# / { sub(/^# /, ""); print name "|" $0 }
              { name = "" }' "$doc")
grep -q '"forward_m"' out/my_robot/summary.json || fail "my_robot: no forward_m metric"
[ -f out/by_hand/brain.json ] || fail "by_hand: no brain.json"

# scripts/plot.sh: remakes the plots (with gnuplot), rejects what is not a run folder
# (with the installed playful-plot, the one this build made), also without the run's plot.gp
plot=$source/scripts/plot.sh
export PLAYFUL_PLOT=$scratch/prefix/bin/playful-plot
weird="$scratch/a run 'with' \"quotes\" \$HOME"
cp -r out/my_robot "$weird"
rm -f "$weird"/*.png "$weird/plot.gp"
if command -v gnuplot >/dev/null 2>&1; then
  bash "$plot" "$weird" >/dev/null || fail "plot.sh on a folder with quotes and spaces"
  for f in sensors motors learning track; do
    [ -f "$weird/$f.png" ] || fail "plot.sh wrote no $f.png"
  done
  [ -f "$weird/plot.gp" ] || fail "plot.sh wrote no plot.gp"
fi
expect_bad() {
  local needle=$1 code err
  shift
  err=$(bash "$plot" "$@" 2>&1 >/dev/null) && code=0 || code=$?
  [ "$code" -eq 2 ] || { fail "plot.sh $* -> exit $code, expected 2"; return; }
  case "$err" in error:*"$needle"*) ;; *) fail "plot.sh $* -> '$err' does not say '$needle'" ;; esac
}
expect_bad "does not exist" "$scratch/no such folder"
expect_bad "not a folder" "$scratch/project/main.cpp"
expect_bad "no series.csv" "$scratch/project"
expect_bad "usage"

[ "$failures" -eq 0 ] || { echo "docs_samples: $failures failures"; exit 1; }
echo "docs_samples: ${#programs[@]} programs from docs/writing-a-simulation.md built against the installed package and ran"

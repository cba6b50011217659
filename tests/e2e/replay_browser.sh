#!/usr/bin/env bash
# The replay viewer (docs/viewer.md): --replay-fps is checked like every option; a short dog run
# with --replay writes replay/, which chromium (headless, software WebGL, driven by
# playwright-core) opens from the file system: replay_browser.mjs checks the page, and the
# plots of a longer replay, and keeps screenshots in SCRATCH_DIR/shots. A missing chromium, node or npm package fails the test.
#   replay_browser.sh BIN_DIR NODE_MODULES_DIR SCRATCH_DIR
set -euo pipefail
bin=$1 modules=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"
mkdir -p "$scratch"
command -v node >/dev/null || { echo "FAIL: node not found (scripts/install-deps.sh installs nodejs)"; exit 1; }
[ -f "$modules/three/build/three.cjs" ] ||
  { echo "FAIL: three.js not found in $modules (scripts/install-web.sh installs it)"; exit 1; }

# a bad --replay-fps is one line and exit 2, nothing written
set +e
"$bin/dog_barriers" --replay --replay-fps 0 --out "$scratch/bad" 2>"$scratch/bad.err"
code=$?
set -e
[ "$code" = 2 ] || { echo "FAIL: --replay-fps 0 exited $code"; exit 1; }
grep -qx 'error: --replay-fps: 0 is out of range (0, 1000\]' "$scratch/bad.err" ||
  { echo "FAIL: --replay-fps 0 said: $(cat "$scratch/bad.err")"; exit 1; }
[ ! -e "$scratch/bad" ] || { echo "FAIL: --replay-fps 0 left $scratch/bad"; exit 1; }

# 12 simulated seconds of the dog: 301 frames, two modes windows
PLAYFUL_THREE_JS=$modules/three/build/three.cjs \
  "$bin/dog_barriers" --quiet --simtime 12s --replay --no-plots --out "$scratch/run"
for f in index.html viewer.js three.js manifest.json manifest.js chunks/chunk_000000.js; do
  [ -s "$scratch/run/replay/$f" ] || { echo "FAIL: replay/$f missing"; exit 1; }
done
grep -q '"frames": 301' "$scratch/run/replay/manifest.json" ||
  { echo "FAIL: manifest.json does not say 301 frames"; exit 1; }

# a minute at 50 frames per second: 3001 frames in 4 chunks, 8 or 9 frames per plot pixel column
PLAYFUL_THREE_JS=$modules/three/build/three.cjs \
  "$bin/dog_barriers" --quiet --simtime 60s --replay --replay-fps 50 --no-plots --out "$scratch/long"
grep -q '"chunks": 4' "$scratch/long/replay/manifest.json" ||
  { echo "FAIL: the minute's manifest.json does not say 4 chunks"; exit 1; }

node "$here/replay_browser.mjs" "$modules" "$scratch/run/replay" "$scratch/shots" --long "$scratch/long/replay"

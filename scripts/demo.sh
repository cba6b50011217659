#!/usr/bin/env bash
# Installs what is missing, builds, then runs the dog in the barrier arena for a few simulated
# minutes and writes its frames, video and plots into out/demo/.
#   scripts/demo.sh [--simtime 5m] [more dog_barriers options]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build"
cd "$root"
./build/bin/dog_barriers --simtime 5m --out out/demo --frames --video "$@"
echo "demo: frames in out/demo/frames/, video out/demo/video.mp4, plots out/demo/*.png, data out/demo/series.csv and summary.json"

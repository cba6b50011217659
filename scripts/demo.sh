#!/usr/bin/env bash
# Installs what is missing, builds, then runs the dog in the barrier arena for a few simulated
# minutes and writes its video, plots and six stills taken from the video into out/demo/
# (stills/still_1.png .. still_6.png, from the start to the end). --frames adds a PNG for every
# frame of the video (frames/, 7,500 files and some 500 MB for the 5 minutes).
#   scripts/demo.sh [--simtime 5m] [--frames] [more dog_barriers options]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build"
cd "$root"
./build/bin/dog_barriers --simtime 5m --out out/demo --video "$@"

# six stills, evenly over the video's frames
rm -rf out/demo/stills
mkdir -p out/demo/stills
frames=$(ffprobe -v error -select_streams v:0 -count_packets -show_entries stream=nb_read_packets \
  -of csv=p=0 out/demo/video.mp4)
step=$(( frames > 6 ? (frames - 1) / 5 : 1 ))
ffmpeg -v error -i out/demo/video.mp4 -vf "select='not(mod(n\,$step))'" -fps_mode vfr \
  -frames:v 6 out/demo/stills/still_%d.png
echo "demo: video out/demo/video.mp4, stills out/demo/stills/, plots out/demo/*.png, data out/demo/series.csv and summary.json"

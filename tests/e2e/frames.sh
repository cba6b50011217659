#!/usr/bin/env bash
# Frames and video from a program: the frame rate counts simulated time, PNGs are written, and
# ffmpeg (when installed) makes a video that ffprobe accepts.
#   frames.sh BIN_DIR SCRATCH_DIR
set -euo pipefail
bin=$1 scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"

# 2 simulated seconds at 10 fps: frames at t = 0, 0.1, ..., 1.9 or 2.0
"$bin/crawler" --quiet --simtime 2s --frames --fps 10 --size 160x120 --out "$scratch/png" --no-plots
count=$(ls "$scratch/png/frames" | grep -c '^frame_[0-9]\{6\}\.png$')
if [ "$count" -lt 20 ] || [ "$count" -gt 21 ]; then echo "FAIL: $count frames for 2 s at 10 fps"; exit 1; fi
head -c 8 "$scratch/png/frames/frame_000000.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" ||
  { echo "FAIL: frame_000000.png is not a PNG"; exit 1; }

if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
  "$bin/crawler" --quiet --simtime 2s --video --fps 10 --size 160x120 --out "$scratch/video" --no-plots
  frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=codec_name,nb_read_frames \
           -of csv=p=0 "$scratch/video/video.mp4")
  case "$frames" in h264,2[01]) ;; *) echo "FAIL: ffprobe says '$frames'"; exit 1 ;; esac
  [ ! -e "$scratch/video/frames" ] || { echo "FAIL: --video alone wrote frames"; exit 1; }
  echo "frames: 2 passed, 0 failed"
else
  echo "frames: ffmpeg is not installed, the video check is skipped"
  echo "frames: 1 passed, 0 failed"
fi

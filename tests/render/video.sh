#!/bin/sh
# flexgraph run ... --video end to end: the snapshot frames of a cantilever
# (its tube coloured by the beam's elementEnergyDensity) become an H.264 MP4
# whose frame count (ffprobe) is the number of frames written. ffmpeg is
# optional (the program refuses --video without it): without ffmpeg and
# ffprobe the test is skipped with 77 (ctest's SKIP_RETURN_CODE).
# Usage: video.sh FLEXGRAPH SOURCE_DIR WORK_DIR
set -eu
flexgraph=$1 source=$2 work=$3/video_test
if ! command -v ffmpeg >/dev/null 2>&1 || ! command -v ffprobe >/dev/null 2>&1; then
  echo "ffmpeg or ffprobe is not installed: skipped"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$flexgraph" run "$source/tests/data/render/cantilever_colored.xml" --steps 20 --every 5 --quiet \
  --output "$work/out" --snapshots "$work/frames" --video "$work/out/beam.mp4"
frames=$(ls "$work/frames" | grep -c '^frame_.*\.png$')
[ "$frames" -eq 5 ] || { echo "expected 5 frames (steps 0, 5, ..., 20), found $frames"; exit 1; }
info=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "$work/out/beam.mp4")
echo "ffprobe: $info"
[ "$info" = "h264,320,180,$frames" ] || { echo "expected h264,320,180,$frames"; exit 1; }
# No partial file is left beside the video.
if ls -a "$work/out" | grep -q partial; then
  echo "a partial video file was left behind"
  exit 1
fi
echo "ok: $frames frames in $work/out/beam.mp4"

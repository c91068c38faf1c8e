#!/bin/sh
# The README's spoken demo: renders scenes/merhaba-speech.toml (the Chapter 8 script timed by
# espeak-ng) with yuz, keeps its movie (H.264 + AAC, the speech muxed in) and tiles every fifth
# preview frame into a strip with OpenImageIO's oiiotool. Usage:
#   tools/demo/make_speech_demo.sh BUILD/yuz [OUT_DIR]
# OUT_DIR defaults to data/demo; SPP (default 24) sets the samples per pixel.
set -eu
yuz=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(realpath -m "${2:-$root/data/demo}")
spp=${SPP:-24}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

"$yuz" render "$root/scenes/merhaba-speech.toml" --spp "$spp" -o "$work/render" --quiet
cp "$work/render/merhaba-speech.mp4" "$out/merhaba-speech.mp4"

# Every fifth frame, 160x120 cells, six to a row.
set --
for png in $(ls "$work/render/preview/"*.png | awk 'NR % 5 == 1'); do
    set -- "$@" "$png"
done
oiiotool "$@" --mosaic:pad=2:fit=160x120 "6x$(( ($# + 5) / 6 ))" -o "$out/merhaba-speech-frames.png"
echo "wrote $out/merhaba-speech.mp4 and $out/merhaba-speech-frames.png"

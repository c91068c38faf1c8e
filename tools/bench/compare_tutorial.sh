#!/usr/bin/env bash
# Paths per second, yuz against Embree's own tutorial path tracer (Debian embree-tools), on
# yuz bench's comparison scene at equal path length (README "Rendering and benchmarks").
# Runs alternate (yuz, tutorial, yuz, tutorial, ...) so both see the same load; each pair's
# ratio is printed, then the medians of the pairs' ratios.
#
#   tools/bench/compare_tutorial.sh BUILD/yuz [PAIRS] [WORK_DIR]   (WORK_DIR: /tmp/yuz-compare-tutorial)
#
# By wall time: yuz's paths/s (its render only) against the tutorial's mean frame rate over 3
# frames after a warm-up frame, times 640 x 480 x 16. By CPU time: yuz's "paths per CPU s"
# against the tutorial's CPU time per frame, that of a 5-frame run minus a 1-frame run, over 4
# (which removes its loading and tree build).
set -euo pipefail

yuz=$(realpath "${1:?usage: compare_tutorial.sh YUZ [PAIRS] [WORK_DIR]}")
pairs=${2:-5}
work=${3:-${TMPDIR:-/tmp}/yuz-compare-tutorial}  # the mesh is kept there for later runs
mkdir -p "$work"
cd "$work"
[[ -f sphere63k.obj ]] || "$yuz" bench --make-mesh sphere63k.obj > /dev/null
command -v pathtracer > /dev/null || { echo "pathtracer not found (apt-get install embree-tools)"; exit 1; }

w=640 h=480 spp=16
paths_per_frame=$((w * h * spp))
tutorial=(pathtracer -i sphere63k.obj --vp 0 0 3 --vi 0 0 0 --vu 0 1 0 --fov 45 --size "$w" "$h"
          --spp "$spp" --max-path-length 4 --threads 2 --directionallight -1 -1 -1 3 3 3
          --ambientlight 0.3 0.3 0.3)
cpu_of() {  # command... -> user + system seconds
    /usr/bin/time -f '%U %S' -o cpu.txt "$@" > /dev/null 2>&1
    awk '{print $1 + $2}' cpu.txt
}

printf '%4s %12s %12s %12s %12s %8s %8s\n' pair "yuz paths/s" "tut paths/s" "yuz /CPU s" \
    "tut /CPU s" "wall" "CPU"
for i in $(seq "$pairs"); do
    out=$("$yuz" bench --obj sphere63k.obj --camera-pos 0,0,3 --look-at 0,0,0 --up 0,1,0 --fov 45 \
        --sun -1,-1,-1,3 --ambient 0.3 --size "$w,$h" --spp "$spp" --max-depth 4 --threads 2 \
        --only-render -o yuz.exr)
    yuz_wall=$(awk '/^paths\/s/ {print $2}' <<< "$out")
    yuz_cpu=$(awk '/^paths per CPU s/ {print $5}' <<< "$out")
    fps=$("${tutorial[@]}" --benchmark 1 3 2>&1 | awk '/^BENCHMARK_RENDER_AVG / {print $2}')
    one=$(cpu_of "${tutorial[@]}" --benchmark 0 1)
    five=$(cpu_of "${tutorial[@]}" --benchmark 0 5)
    awk -v i="$i" -v yw="$yuz_wall" -v yc="$yuz_cpu" -v fps="$fps" -v one="$one" -v five="$five" \
        -v n="$paths_per_frame" 'BEGIN {
            tw = fps * n; tc = n / ((five - one) / 4);
            printf "%4d %12.0f %12.0f %12.0f %12.0f %8.3f %8.3f\n", i, yw, tw, yc, tc, yw / tw, yc / tc
        }'
done | tee pairs.txt
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
echo "median ratio yuz / tutorial: wall $(awk '{print $6}' pairs.txt | median)," \
    "CPU $(awk '{print $7}' pairs.txt | median) (load now: $(cut -d' ' -f1-3 /proc/loadavg))"

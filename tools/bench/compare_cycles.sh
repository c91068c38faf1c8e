#!/usr/bin/env bash
# Error at equal time, yuz against Blender Cycles, on yuz bench's comparison scene (the
# 63k-triangle bumpy sphere, a sun and a constant sky; see tools/bench/cycles_scene.py).
# Optional and slow (minutes): never run by CI. Needs Blender 3.4 (apt-get install blender).
#
#   tools/bench/compare_cycles.sh BUILD/yuz [WORK_DIR] [REFERENCE_SPP]   (WORK_DIR: /tmp/yuz-compare-cycles)
#
# Each renderer's converged image (REFERENCE_SPP samples, default 2048) is its reference, so
# the RMS error measures noise, not the small differences between the two renderers' models
# (those are printed too, as the error between the two references). For yuz at 16, 64 and 256
# samples per pixel, Cycles then renders for the same time as yuz took (the median of three
# runs; Cycles' time limit, like yuz's "render s", counts rendering only, not loading or
# building the tree).
set -euo pipefail

yuz=$(realpath "${1:?usage: compare_cycles.sh YUZ [WORK_DIR] [REFERENCE_SPP]}")
work=${2:-${TMPDIR:-/tmp}/yuz-compare-cycles}  # the references are kept there for later runs
ref_spp=${3:-2048}
here=$(dirname "$(realpath "$0")")
size_w=320 size_h=240
mkdir -p "$work"
cd "$work"

scene=(--camera-pos 0,0,3 --look-at 0,0,0 --up 0,1,0 --fov 45 --sun -1,-1,-1,3 --ambient 0.3
       --size "$size_w,$size_h" --max-depth 4 --threads 2 --only-render)
[[ -f sphere63k.obj ]] || "$yuz" bench --make-mesh sphere63k.obj > /dev/null

yuz_render() {  # SPP OUT.exr -> prints yuz's render seconds
    "$yuz" bench --obj sphere63k.obj "${scene[@]}" --spp "$1" -o "$2" | awk '/^render s/ {print $3}'
}
cycles_render() {  # SPP SECONDS OUT.exr
    blender -b --factory-startup --python "$here/cycles_scene.py" -- sphere63k.obj "$3" \
        "$size_w" "$size_h" "$1" "$2" > "$3.log" 2>&1
}
cycles_samples() {  # OUT.exr -> the samples Cycles finished in its time limit (from its log)
    grep -o 'Sample [0-9]*/' "$1.log" | tr -dc '0-9\n' | sort -n | tail -1
}
rms() {  # A.exr B.exr: RMS error of the beauty (R, G, B)
    # (oiiotool's status says the images differ, which they do)
    { oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --diff 2>&1 || true; } | awk '/RMS error/ {print $NF}'
}

[[ -f yuz_ref.exr ]] || yuz_render "$ref_spp" yuz_ref.exr > /dev/null
[[ -f cycles_ref.exr ]] || cycles_render "$ref_spp" 0 cycles_ref.exr
echo "RMS between the two references: $(rms yuz_ref.exr cycles_ref.exr)"
# Cycles spp: what Cycles finished in yuz's time. Its first samples come only after a fixed
# start (about half a second here), so at 16 spp it is that start more than its sampling
# that is compared; the ratio of the two errors at the same time is the last column.
printf '%8s %10s %12s %12s %10s %8s\n' "yuz spp" "seconds" "yuz RMS" "Cycles RMS" "Cycles spp" \
    "ratio"
for spp in 16 64 256; do
    # yuz's time is the median of three renders (the same image each time), so that a run
    # slowed by other jobs does not hand Cycles a longer budget.
    seconds=$(for run in 1 2 3; do yuz_render "$spp" "yuz_$spp.exr"; done | sort -g | sed -n 2p)
    cycles_render "$spp" "$seconds" "cycles_$spp.exr"
    yuz_rms=$(rms "yuz_$spp.exr" yuz_ref.exr)
    cycles_rms=$(rms "cycles_$spp.exr" cycles_ref.exr)
    printf '%8s %10s %12s %12s %10s %8.2f\n' "$spp" "$seconds" "$yuz_rms" "$cycles_rms" \
        "$(cycles_samples "cycles_$spp.exr")" "$(awk -v a="$yuz_rms" -v b="$cycles_rms" 'BEGIN {print a / b}')"
done

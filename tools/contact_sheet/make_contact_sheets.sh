#!/bin/sh
# Contact sheets of the default head, rendered by yuz itself: each cell is one frame of a small
# scene (a held letter, an expression, a blink, a gaze) rendered with `yuz render --frame`, and
# the cells are tiled with OpenImageIO's oiiotool. Usage:
#   tools/contact_sheet/make_contact_sheets.sh BUILD/yuz [HEAD_DIR] [OUT_DIR]
# Defaults: data/heads/default and HEAD_DIR/previews. Cells are 256 px wide at 16 spp.
set -eu
yuz=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
head=$(realpath "${2:-$root/data/heads/default}")
out=$(realpath -m "${3:-$head/previews}")
spp=${SPP:-16}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# scene NAME TEXT CAMERA_POSITION LOOK_AT FOCAL WIDTH HEIGHT [EXTRA_ANIMATION]
scene() {
    cat >"$work/$1.toml" <<TOML
head = "$head"
[script]
text = '$2'
[animation]
fps = 25
letter_duration = 0.04
lead_in = ${LEAD_IN:-0.04}
lead_out = 0.04
$8
[camera]
position = [$3]
look_at = [$4]
focal_length_mm = $5
[[light]]
type = "rect"
name = "key"
position = [-380.0, 300.0, 520.0]
u = [175.2, 0.0, 133.1]
v = [-41.7, -144.4, 54.9]
color = [1.0, 0.96, 0.9]
intensity = 6.0
[[light]]
type = "rect"
name = "fill"
position = [260.0, -20.0, 480.0]
u = [0.0, 90.0, 0.0]
v = [90.0, 0.0, 0.0]
intensity = 2.5
# A soft fill by the lens, a little below it, as a film close-up has: without it the key and
# the side fill cannot reach into an open mouth, which then reads as a black hole.
[[light]]
type = "rect"
name = "lens_fill"
position = [-60.0, -130.0, 700.0]
u = [0.0, 120.0, 0.0]
v = [120.0, 0.0, 0.0]
intensity = 25.0
[[light]]
type = "environment"
name = "surround"
color = [0.6, 0.65, 0.7]
intensity = 0.25
[render]
width = $6
height = $7
spp = $spp
shutter_degrees = 0.0
motion_steps = 1
[output]
directory = "$work/$1"
pattern = "$1.####.exr"
movie = false
png_previews = true
TOML
}

# render NAME FRAME CELL: one frame of scene NAME as cell CELL.png (no labels: the README
# lists each sheet's cells in order, row by row)
render() {
    "$yuz" render "$work/$1.toml" --frame "$2" --quiet >/dev/null
    cp "$work/$1/preview/$1.$(printf %04d "$2").png" "$work/cell_$3.png"
}

sheet() {  # sheet OUT COLUMNS CELL...
    name=$1 cols=$2
    shift 2
    files=""
    for c in "$@"; do files="$files $work/cell_$c.png"; done
    # shellcheck disable=SC2086
    oiiotool $files --mosaic:pad=2 "${cols}x$(((($# + cols - 1) / cols)))" \
        -d uint8 -o "$out/$name.png"
    # keep the committed sheets small: the big ones at three quarters
    if [ "$(stat -c %s "$out/$name.png")" -gt 500000 ]; then
        oiiotool "$out/$name.png" --resize 75% -d uint8 -o "$out/$name.png"
    fi
}

face='0.0, 0.0, 560.0'
scene neutral_front 'm' '0.0, 10.0, 1000.0' '0.0, -25.0, 20.0' 70.0 256 320 ''
scene neutral_34 'm' '574.0, 10.0, 840.0' '0.0, -25.0, 20.0' 70.0 256 320 ''
scene neutral_profile 'm' '1000.0, 10.0, 20.0' '0.0, -25.0, 20.0' 70.0 256 320 ''
render neutral_front 2 front
render neutral_34 2 three-quarter
render neutral_profile 2 profile
sheet neutral 3 front three-quarter profile

# Every visual class, one per frame (frames 2..13), mouth close-up, front and three-quarter.
scene letters 'abcdefhlorsu' '0.0, -55.0, 420.0' '0.0, -68.0, 85.0' 120.0 256 192 ''
scene letters_34 'abcdefhlorsu' '180.0, -55.0, 380.0' '0.0, -68.0, 85.0' 120.0 256 192 ''
cells=""
i=2
for l in a b c d e f h l o r s u; do
    render letters $i "$l"
    cells="$cells $l"
    i=$((i + 1))
done
# shellcheck disable=SC2086
sheet letters 4 $cells
render letters_34 2 a_34
render letters_34 3 b_34
render letters_34 5 d_34
render letters_34 7 f_34
render letters_34 10 o_34
render letters_34 13 u_34
sheet letters_34 3 a_34 b_34 d_34 f_34 o_34 u_34

# Each expression at levels 3 and 10, held on a closed-lip m (frames 2..13).
text=""
cells=""
for e in HAPPINESS SADNESS ANGER SURPRISE FEAR DISGUST; do
    for n in 3 10; do
        text="$text\\b{$e $n}m\\e{$e -1}"
        cells="$cells ${e}_$n"
    done
done
scene expressions "$text" "$face" '0.0, -22.0, 60.0' 62.0 256 320 ''
i=2
for c in $cells; do
    render expressions $i "$c"
    i=$((i + 1))
done
# shellcheck disable=SC2086
sheet expressions 4 $cells

# Overlays SMILE and EYEBROW at 10, a blink of both eyes (closing, closed), a gaze and a gaze
# with the pupils wide.
scene overlays '\b{SMILE 10}m\e{SMILE -1}\b{EYEBROW 10}m' "$face" '0.0, -22.0, 60.0' 62.0 256 320 ''
render overlays 2 SMILE_10
render overlays 3 EYEBROW_10
# The eye cells are as tall as the others: a mosaic's cells are all the size of its largest.
LEAD_IN=0.4 scene blink '\b{BLINK 0 3}a' '0.0, 5.0, 420.0' '0.0, 0.0, 75.0' 55.0 256 320 \
    'blink_close_duration = 0.12'
render blink 3 blink_closing
render blink 5 blink_closed
scene gaze '\b{EYEGAZE 30 15}e' '0.0, 5.0, 420.0' '0.0, 0.0, 75.0' 55.0 256 320 ''
render gaze 2 gaze_left_up
scene pupils '\b{EYEGAZE -20 -10}\b{PUPILSIZE 7}e' '0.0, 5.0, 420.0' '0.0, 0.0, 75.0' 55.0 256 320 ''
render pupils 2 gaze_right_down_pupils_7mm
sheet overlays_eyes 2 SMILE_10 EYEBROW_10 blink_closing blink_closed gaze_left_up \
    gaze_right_down_pupils_7mm

# Hair and skin up close (512 px cells): the left eye with its brow, lashes and the skin's
# pores, and the head from three-quarters with its scalp hair.
scene closeup_eye 'e' '60.0, 25.0, 330.0' '16.0, 5.0, 73.0' 85.0 512 384 ''
render closeup_eye 2 eye
scene closeup_head 'm' '360.0, 40.0, 600.0' '0.0, 5.0, 10.0' 75.0 512 384 ''
render closeup_head 2 head
sheet closeup 2 eye head
echo "contact sheets in $out"

#!/usr/bin/env bash
# End-to-end: a real single-node Slurm cluster renders a small clip as a job array in several
# chunks; the frames must equal a single `yuz render` of the same clip, pixel for pixel. Then a
# task is killed: the finish job must not make a movie, `yuz farm finish` names the missing
# frames, and resubmitting completes the clip with the same frames.
#   slurm_test.sh YUZ_EXECUTABLE SCENE WORK_DIR
set -uo pipefail
yuz=$1 scene=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
if [ "$(id -u)" -ne 0 ] || ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  echo "SKIP: needs root and slurm-wlm + munge installed (CI has both)"
  exit 77
fi
# shellcheck source=slurm_cluster.sh
source "$here/slurm_cluster.sh"
rm -rf "$work"
mkdir -p "$work"
trap slurm_stop EXIT
slurm_start "$work/cluster" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Frames equal pixel for pixel (every channel; headers hold a render time, so not the bytes).
same_frames() {
  local a=$1 b=$2 f n=0
  for f in "$a"/*.exr; do
    n=$((n + 1))
    idiff -q -fail 0 -failpercent 0 -hardfail 0 -a "$f" "$b/$(basename "$f")" > /dev/null 2>&1 \
      || { echo "differs: $(basename "$f")"; return 1; }
  done
  [ "$n" -gt 0 ] && [ "$n" -eq "$(ls "$b"/*.exr | wc -l)" ]
}

job_ids() { sed -n 's/^render job \([0-9]*\) .*finish job \([0-9]*\)$/\1 \2/p' "$1"; }

echo "== one render"
"$yuz" render "$scene" -o "$work/single" --quiet > "$work/single.log" 2>&1 || fail "single render"
frames=$(ls "$work/single"/*.exr | wc -l)
echo "$frames frames"

echo "== the same clip on Slurm in chunks of 3"
"$yuz" farm slurm "$scene" --chunk 3 --cpus-per-task 1 -o "$work/farm" > "$work/submit.log" 2>&1 \
  || { cat "$work/submit.log"; fail "submit"; }
cat "$work/submit.log"
read -r render finish < <(job_ids "$work/submit.log")
slurm_wait "$render" "$finish" || fail "jobs did not finish"
[ "$(slurm_state "$finish")" = "COMPLETED " ] || fail "finish job state: $(slurm_state "$finish")"
same_frames "$work/single" "$work/farm" || fail "farm frames differ from the single render"
[ -s "$work/farm/small.mp4" ] || fail "no movie from the finish job"
grep -q "renders frames 1-3" "$work"/farm/slurm/render-*_0.log || fail "task 0 did not render 1-3"

echo "== a killed task, then a resubmission"
"$yuz" farm slurm "$scene" --chunk 3 --cpus-per-task 1 -o "$work/killed" > "$work/submit2.log" 2>&1 \
  || fail "submit 2"
read -r render finish < <(job_ids "$work/submit2.log")
# Task 1 is cancelled while it waits or killed while it renders: either way its frames are
# missing (a frame killed mid-write leaves only a temporary file, never a partial frame).
scancel "${render}_1" || fail "scancel"
slurm_wait "$render" "$finish" || fail "jobs did not finish"
[ "$(slurm_state "$finish")" != "COMPLETED " ] || fail "finish job ran although a task was killed"
[ ! -e "$work/killed/small.mp4" ] || fail "a movie was made from an incomplete clip"
if "$yuz" farm finish "$scene" -o "$work/killed" > "$work/finish.log" 2>&1; then
  fail "farm finish accepted an incomplete clip"
fi
cat "$work/finish.log"
grep -q "missing or invalid" "$work/finish.log" || fail "farm finish did not name the missing frames"
"$yuz" farm slurm "$scene" --chunk 3 --cpus-per-task 1 -o "$work/killed" > "$work/submit3.log" 2>&1 \
  || fail "resubmit"
read -r render finish < <(job_ids "$work/submit3.log")
slurm_wait "$render" "$finish" || fail "jobs did not finish"
[ "$(slurm_state "$finish")" = "COMPLETED " ] || fail "finish after resubmit: $(slurm_state "$finish")"
same_frames "$work/single" "$work/killed" || fail "resumed frames differ from the single render"
[ -z "$(find "$work/killed" -name '.tmp-*')" ] || fail "temporary files left behind"
[ -s "$work/killed/small.mp4" ] || fail "no movie after resubmitting"
# Only the killed chunk was rendered again: the other tasks found their frames complete.
grep -q "skipped (complete)" "$work"/killed/slurm/render-"$render"_0.log || fail "task 0 did not resume"
grep -q "3 skipped (complete)" "$work"/killed/slurm/render-"$render"_0.log || fail "task 0 re-rendered frames"

echo "== dry run"
"$yuz" farm slurm "$scene" --chunk 4 --partition test --dry-run -o "$work/dry" > "$work/dry.log" 2>&1 \
  || fail "dry run"
grep -q "#SBATCH --array=0-" "$work/dry.log" || fail "dry run printed no sbatch script"
[ ! -e "$work/dry/slurm/render.sbatch" ] || fail "dry run wrote scripts"

if [ "$failures" -eq 0 ]; then
  echo "slurm: 1 passed, 0 failed"
  exit 0
fi
echo "slurm: 0 passed, 1 failed ($failures problems)"
exit 1

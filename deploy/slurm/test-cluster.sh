#!/usr/bin/env bash
# The real-SLURM test of `liquidsim cluster`: installs Debian's slurm-wlm and munge, writes a
# single-node slurm.conf, starts munged, slurmctld and slurmd by hand (no systemd), then
#  1. runs the bundled green_blob shot locally (`liquidsim run`) and through the cluster
#     (`liquidsim cluster submit --wait`), checks every image is the same bytes and reports the
#     wall times;
#  2. submits a short, heavier-framed copy of it with two tile shares per frame, requeues a
#     render task in the middle of a frame, checks that the task resumes from the tile
#     checkpoints and that the images equal a local run's; again with the task cancelled, whose
#     share another task takes over; reports what assembling a frame from its shares cost next
#     to rendering it;
#  3. checks that a run whose simulation fails exits non-zero naming its jobs and their logs.
# Stops the daemons it started, by PID, however it ends. Needs root. Run from anywhere:
#   deploy/slurm/test-cluster.sh            (uses target/release/liquidsim, building it if missing)
set -euo pipefail
cd "$(dirname "$0")/../.."
REPO=$PWD
BIN=${LIQUIDSIM_BIN:-$REPO/target/release/liquidsim}
. "$REPO"/deploy/slurm/single-node.sh

same_images() {
  local a=$1 b=$2 n=0
  for img in "$a"/images/*.png; do
    cmp -s "$img" "$b/images/$(basename "$img")" || fail "$(basename "$img") differs between $a and $b"
    n=$((n + 1))
  done
  [ "$n" = "$(ls "$b"/images/*.png | wc -l)" ] || fail "$b has other images than $a"
  [ "$n" -gt 0 ] || fail "no images in $a"
  echo "$n"
}

# 1. The bundled shot, locally and through the cluster.
SCENE=$REPO/scenes/green_blob.toml
say "local run of green_blob"
t=$SECONDS
"$BIN" --quiet run "$SCENE" -o "$WORK"/local >"$WORK"/local.log 2>&1 || fail "local run failed"
LOCAL=$((SECONDS - t))
say "cluster run of green_blob (2 tasks)"
t=$SECONDS
"$BIN" --quiet cluster submit "$SCENE" -o "$WORK"/cluster --tasks 2 --wait \
  >"$WORK"/submit.log 2>&1 || { cat "$WORK"/submit.log; fail "cluster submit --wait failed"; }
CLUSTER=$((SECONDS - t))
n=$(same_images "$WORK"/local "$WORK"/cluster)
# The render tasks may start once the simulation has: how far apart were its end and the first image?
SIM_END=$(stat -c %Y "$WORK"/cluster/slurm/simulate.exit)
FIRST=$(stat -c %Y "$WORK"/cluster/images/000000.png)
say "first image written $((SIM_END - FIRST)) s before the simulation ended (negative: after)"
say "ok: $n images identical; wall time local ${LOCAL} s, cluster ${CLUSTER} s"
awk -v l="$LOCAL" -v c="$CLUSTER" 'BEGIN { printf "cluster/local wall time: %.2f (target <= 1.5)\n", c / l }'

# 2. Two tile shares per frame, a task requeued in the middle of a frame.
HEAVY=$WORK/heavy.toml
sed -e 's/^duration = 1.5/duration = 0.04/' -e 's/^resolution = \[320, 240\]/resolution = [480, 360]/' \
  "$SCENE" >"$HEAVY"
grep -q '^duration = 0.04' "$HEAVY" && grep -q '480, 360' "$HEAVY" || fail "cannot shorten the scene"
"$BIN" --quiet run "$HEAVY" -o "$WORK"/heavy-local >"$WORK"/heavy-local.log 2>&1 || fail "local run failed"
# Submits the heavy scene with 2 tasks and 2 tile shares per frame, and, in the middle of frame 0,
# requeues (scontrol requeue) or cancels (scancel) the task holding one of its shares; checks that
# the share is taken over, resumes from the tile checkpoints and the images equal the local run's.
interrupted_run() {
  local action=$1 run=$WORK/heavy-$1 ing past
  case $action in
    requeue) ing=requeuing past=requeued ;;
    cancel) ing=cancelling past=cancelled ;;
  esac
  say "cluster run with 2 tile shares per frame; $ing a task mid-frame"
  "$BIN" --quiet cluster submit "$HEAVY" -o "$run" --tasks 2 --tiles-per-frame 2 --wait \
    >"$run.log" 2>&1 &
  local submit=$!
  # The task to interrupt is the one holding a share of frame 0 that is not done yet.
  holder() {
    local c
    for c in "$run"/claims/000000.tiles-*-of-2.claim.1; do
      [ -e "$c" ] && [ ! -e "${c%.claim.1}.done" ] && { sed -n 's/^job=//p' "$c"; return 0; }
    done
    return 1
  }
  tiles_started() { [ "$(ls "$run"/tiles/000000 2>/dev/null | grep -c '^tile_')" -ge 4 ] && holder >/dev/null; }
  poll 60 tiles_started || fail "no tiles of frame 0 appeared"
  local task
  task=$(holder) || fail "no task holds a share of frame 0"
  case $action in
    requeue) scontrol requeue "$task" || fail "scontrol requeue $task failed" ;;
    cancel) scancel "$task" || fail "scancel $task failed" ;;
  esac
  [ ! -e "$run"/images/000000.png ] || fail "frame 0 finished before it could be $past"
  say "$past task $task with $(ls "$run"/tiles/000000 | grep -c '^tile_') tiles of frame 0 done"
  if [ $action = requeue ]; then
    wait $submit || { cat "$run.log"; fail "the requeued run failed"; }
  else
    if wait $submit; then fail "--wait exited 0 although task $task was cancelled"; fi
    grep -q "render task $task: CANCELLED" "$run.log" || { cat "$run.log"; fail "the cancelled task is not named"; }
  fi
  [ "$(grep -c 'cluster work' "$run"/slurm/render.sh)" = 1 ] || fail "render.sh runs no worker"
  grep -h "taken over from job $task " "$run"/slurm/render-*.out ||
    { cat "$run"/slurm/render-*.out; fail "nobody took the $past task's claim over"; }
  # The unit taken over loads the tiles rendered before the interruption, not rendering them again.
  local resumed
  resumed=$(cat "$run"/slurm/render-*.out | awk -v t="taken over from job $task " '
    index($0, t) { on = 1; next }
    on && /tiles resumed/ { match($0, /[0-9]+ tiles resumed/); print substr($0, RSTART, RLENGTH); exit }')
  [ -n "$resumed" ] && [ "${resumed%% *}" -gt 0 ] ||
    { cat "$run"/slurm/render-*.out; fail "the $past task's share did not resume from its tile checkpoints"; }
  n=$(same_images "$WORK"/heavy-local "$run")
  say "ok: the share of the $past task resumed ($resumed); $n images identical to the local run"
}
interrupted_run requeue
grep -q "earlier run of this job" "$WORK"/heavy-requeue/slurm/render-*.out &&
  say "(the requeued task took its own claim back)"
interrupted_run cancel
grep -q "is gone" "$WORK"/heavy-cancel/slurm/render-*.out || fail "the cancelled task's claim was not found dead"

# What the last share spent assembling the image, next to what rendering a frame takes.
ASSEMBLY=$(grep -ho "assembled from 2 shares' tiles in [0-9.]* ms" "$WORK"/heavy-*/slurm/render-*.out |
  awk '{ s += $(NF-1); n++ } END { if (n) printf "%.1f", s / n }')
RENDER=$(grep '^frame' "$WORK"/heavy-local.log | grep -o ' in [0-9.]* s,' | awk '{ s += $2; n++ } END { printf "%.2f", s / n }')
[ -n "$ASSEMBLY" ] || fail "no share reported assembling an image"
awk -v a="$ASSEMBLY" -v r="$RENDER" 'BEGIN {
  printf "assembling a frame from 2 shares: %.1f ms, rendering it: %.2f s (%.2f %%, target < 5 %%)\n", a, r, a / 10 / r }'
# 3. A failing job: the scene file vanishes between the submission and the simulate job's start
# (the jobs may begin 5 s after the submission).
cp "$HEAVY" "$WORK"/gone.toml
"$BIN" --quiet cluster submit "$WORK"/gone.toml -o "$WORK"/failing --tasks 2 --wait \
  --sbatch-arg=--begin=now+5 >"$WORK"/failing.log 2>&1 &
SUBMIT=$!
scripts_written() { [ -e "$WORK"/failing/slurm/render.sh ]; }
poll 30 scripts_written || fail "submit wrote no scripts"
rm "$WORK"/gone.toml
if wait $SUBMIT; then
  cat "$WORK"/failing.log
  fail "cluster submit --wait exited 0 although its jobs failed"
fi
grep -q "simulate job [0-9]*: FAILED" "$WORK"/failing.log && grep -q "render task [0-9_]*: FAILED" "$WORK"/failing.log ||
  { cat "$WORK"/failing.log; fail "the failed jobs are not named"; }
for log in $(grep -o "log /[^ ]*" "$WORK"/failing.log | cut -d' ' -f2); do
  [ -s "$log" ] || fail "named log $log is missing"
done
grep -q "will not come: the simulation failed" "$WORK"/failing/slurm/render-*.out ||
  { tail -n 5 "$WORK"/failing/slurm/*.out; fail "the render tasks do not say why they stopped"; }
say "ok: a failed run exits non-zero naming its jobs and their logs"
say "passed"

#!/usr/bin/env bash
# Makes the showcase film on a single-node SLURM cluster of this machine (docs/showcase.md):
# `liquidsim cluster submit scenes/showcase.toml` runs one job that simulates and an array of
# render tasks that mesh and render frames as they are written, each frame's tiles split into
# shares taken by different tasks; then `liquidsim video` assembles the film. Prints each
# stage's wall time and the peak resident memory of the simulating and the rendering processes,
# sampled from /proc while they run. Needs root (it starts its own SLURM). Run from anywhere:
#   deploy/slurm/showcase.sh [RUN_DIR]     (default out/showcase; TASKS=2 SHARES=2 by default)
# The run directory keeps frames, meshes, images and showcase.mp4; it is not tracked by git.
set -euo pipefail
cd "$(dirname "$0")/../.."
REPO=$PWD
BIN=${LIQUIDSIM_BIN:-$REPO/target/release/liquidsim}
RUN=$(realpath -m "${1:-$REPO/out/showcase}")
TASKS=${TASKS:-2}
SHARES=${SHARES:-2}
. "$REPO"/deploy/slurm/single-node.sh

"$BIN" check "$REPO"/scenes/showcase.toml >/dev/null || fail "scenes/showcase.toml does not pass check"
say "submitting the showcase: $TASKS render tasks, $SHARES tile shares a frame -> $RUN"
t=$SECONDS
"$BIN" --quiet cluster submit "$REPO"/scenes/showcase.toml -o "$RUN" --tasks "$TASKS" \
  --tiles-per-frame "$SHARES" --wait >"$WORK"/submit.log 2>&1 &
SUBMIT=$!
# The peak resident set (VmHWM, kB) of every liquidsim process, by its subcommand, until the
# jobs end.
declare -A PEAK=()
while kill -0 $SUBMIT 2>/dev/null; do
  for pid in $(pgrep -f "$BIN" || true); do
    # (A process may end between pgrep and the read: its /proc entry is then gone, silently.)
    kind=$({ tr '\0' ' ' <"/proc/$pid/cmdline"; } 2>/dev/null | grep -oE ' (simulate|work) ' | tr -d ' ') || continue
    hwm=$(awk '/^VmHWM/ { print $2 }' "/proc/$pid/status" 2>/dev/null) || continue
    [ -n "$kind" ] && [ -n "$hwm" ] || continue
    [ "${PEAK[$kind]:-0}" -ge "$hwm" ] || PEAK[$kind]=$hwm
  done
  sleep 2
done
wait $SUBMIT || { cat "$WORK"/submit.log; fail "cluster submit --wait failed"; }
SHOT=$((SECONDS - t))
SIM=$(($(stat -c %Y "$RUN"/slurm/simulate.exit) - $(stat -c %Y "$RUN"/slurm/simulate.sh)))
say "shot done in $SHOT s (the simulate job took $SIM s)"
for kind in "${!PEAK[@]}"; do
  awk -v k="$kind" -v m="${PEAK[$kind]}" 'BEGIN { printf "peak RSS of %s: %.0f MiB\n", k, m / 1024 }'
done
t=$SECONDS
"$BIN" --quiet video "$RUN" -o "$RUN"/showcase.mp4 || fail "liquidsim video failed"
say "film $RUN/showcase.mp4 assembled in $((SECONDS - t)) s"
grep -h ' in [0-9.]* s' "$RUN"/slurm/render-*.out | tail -n 3 || true
say "passed"

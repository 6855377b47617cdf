#!/usr/bin/env bash
# Instruction counts of benches/instructions.rs (callgrind through gungraun, one thread) against
# the committed baseline of this CPU's kernel set, benches/instructions/baseline-<kernels>.txt.
#
#   tools/instructions.sh            print each bench's count and its change against the baseline
#   tools/instructions.sh --check    the same, and exit 1 if any bench rose by more than 3 %
#   tools/instructions.sh --update   write the counts as the new baseline (commit it with the change)
#
# Needs valgrind and gungraun-runner of the gungraun version in Cargo.lock
# (cargo install gungraun-runner --version <that version> --locked).
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-show}"
limit=3
case "$mode" in show | --check | --update) ;; *)
  echo "usage: $0 [--check | --update]" >&2
  exit 2
  ;;
esac

command -v valgrind >/dev/null || { echo "instructions: valgrind is not installed" >&2; exit 1; }
want=$(grep -A1 '^name = "gungraun"$' Cargo.lock | sed -n 's/^version = "\(.*\)"/\1/p')
have=$(gungraun-runner --version 2>/dev/null | awk '{print $NF}' || true)
if [ "$have" != "$want" ]; then
  echo "instructions: gungraun-runner $want is needed (found '${have:-none}'):" \
    "cargo install gungraun-runner --version $want --locked" >&2
  exit 1
fi

# Valgrind runs the AVX2 kernels where the CPU has AVX2 (it never exposes AVX-512), the portable
# ones elsewhere; counts compare only within one kernel set.
if grep -qw avx2 /proc/cpuinfo; then kernels=avx2; else kernels=portable; fi
baseline="benches/instructions/baseline-$kernels.txt"

out=$(cargo bench --locked --bench instructions 2>&1) || { echo "$out" >&2; exit 1; }
# "instructions::stages::sph_step dam_break_10k:(...)" then "  Instructions:  N|M ..."
counts=$(echo "$out" | awk '
  /^instructions::/ { split($1, p, "::"); id = $2; sub(/:.*/, "", id); name = p[3] "." id }
  /^  Instructions:/ && name != "" { split($2, v, "|"); print name, v[1]; name = "" }')
[ -n "$counts" ] || { echo "$out" >&2; echo "instructions: no counts in the bench output" >&2; exit 1; }

if [ "$mode" = --update ]; then
  {
    echo "# Instruction counts of benches/instructions.rs: callgrind through gungraun $want, one thread."
    echo "# kernels: $kernels; cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //');" \
      "$(rustc --version | cut -d' ' -f1-2); $(date -u +%F)"
    echo "$counts"
  } >"$baseline"
  echo "wrote $baseline:"
  cat "$baseline"
  exit 0
fi

if [ ! -f "$baseline" ]; then
  echo "$counts"
  echo "instructions: no baseline for the $kernels kernels ($baseline); record one with" \
    "tools/instructions.sh --update. Nothing compared." >&2
  exit 0
fi

status=0
printf '%-34s %14s %14s %9s\n' bench baseline now change
while read -r name now; do
  base=$(awk -v n="$name" '$1 == n { print $2 }' "$baseline")
  if [ -z "$base" ]; then
    printf '%-34s %14s %14s %9s\n' "$name" - "$now" new
    continue
  fi
  change=$(awk -v a="$base" -v b="$now" 'BEGIN { printf "%+.2f", (b - a) * 100 / a }')
  flag=""
  if awk -v c="$change" -v l="$limit" 'BEGIN { exit !(c > l) }'; then
    flag="  rose by more than $limit %"
    status=1
  fi
  printf '%-34s %14s %14s %8s%%%s\n' "$name" "$base" "$now" "$change" "$flag"
done <<<"$counts"
echo "(kernels: $kernels; baseline $baseline)"
if [ "$mode" = --check ] && [ "$status" -ne 0 ]; then
  echo "instructions: a bench rose by more than $limit % against $baseline; if the rise is" \
    "intended, run tools/instructions.sh --update and commit the baseline with the change" >&2
  exit 1
fi

#!/bin/bash
# Issue 29's pilots (docs/learning.md, "Pilots"): the training recipes compared on two objects,
# the stockpot and the chair, in both conditions, each run to a fixed cap (no stop rule: the
# rule is chosen from these curves) into policies/pilots/<recipe>/. Resumable: a run continues
# from its checkpoint and a finished one is skipped (tools/train_all.sh).
#   tools/pilots.sh [--recipes a,b] [--steps 250000] [--parallel 2]
# Recipe X trains with policies/pilots/ppo_pilot_X.conf.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
recipes=a,b steps=250000 parallel_n=2
while [ $# -gt 0 ]; do
  case "$1" in
    --recipes) recipes="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --parallel) parallel_n="$2"; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "pilots.sh: unknown flag $1 (see --help)" >&2; exit 2 ;;
  esac
done
cd "$here"
IFS=, read -ra rs <<<"$recipes"
for r in "${rs[@]}"; do
  conf="policies/pilots/ppo_pilot_$r.conf"
  [ -f "$conf" ] || { echo "pilots.sh: no recipe '$r' ($conf is missing)" >&2; exit 2; }
  tools/train_all.sh --dest "policies/pilots/$r" --config "$conf" --steps "$steps" --parallel "$parallel_n" \
    --only ideal/ours_stockpot,real/ours_stockpot,ideal/ours_chair,real/ours_chair
done

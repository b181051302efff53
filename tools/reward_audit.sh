#!/usr/bin/env bash
# The reward audit of the trained Ours policies (docs/learning.md, "Why v3 was stopped"): per
# condition and object, the policy (greedy and sampled) and the landscape's best fixed K scored
# with the policy's own training reward on the same held-out goals (seeds from 5001), under
# training's rules. Did PPO reach at least the best constant's return? One CSV row per source
# (results/reward_audit/audit.csv), then tools/analysis/reward_audit_report.py writes summary.md.
# Objects already in the CSV are skipped, so a stopped run resumes (while the policy file is
# unchanged: DIR/ours_<condition>_<object>.sha256).
#   tools/reward_audit.sh [--policies DIR] [--out DIR] [--goals 6] [--jobs 2] [--conditions "ideal real"]
#                         [--best-fixed results/landscape/best_fixed_k.csv]
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
out="$here/results/reward_audit" goals=6 jobs=2 policies="$here/policies" conditions="ideal real"
best_fixed="$here/results/landscape/best_fixed_k.csv"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --goals) goals="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --policies) [ -d "$2" ] || { echo "reward_audit.sh: --policies: no directory '$2'" >&2; exit 2; }; policies="$(cd "$2" && pwd)"; shift 2 ;;
    --conditions) conditions="$2"; shift 2 ;;
    --best-fixed) [ -f "$2" ] || { echo "reward_audit.sh: --best-fixed: no file '$2'" >&2; exit 2; }; best_fixed="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift 2 ;;
    *) echo "reward_audit.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$build/tools/reward_audit" ] || { echo "reward_audit.sh: $build/tools/reward_audit not built (tools/setup.sh)" >&2; exit 2; }
mkdir -p "$out"; out="$(cd "$out" && pwd)"
csv="$out/audit.csv"
cd "$here"  # policy paths in the CSV relative to the repository
for cond in $conditions; do
  case "$cond" in ideal|real) ;; *) echo "reward_audit.sh: unknown condition '$cond' (ideal, real)" >&2; exit 2 ;; esac
  for obj in chair crate laptop monitor stockpot stool; do
    policy="$policies/$cond/ours_$obj.bin"
    policy="${policy#"$here"/}"
    if ! [ -f "$policy" ] || ! [ -f "${policy%.bin}.manifest" ]; then echo "$cond $obj: no trained policy yet ($policy)"; continue; fi
    # The rows belong to one policy file: a retrained (or re-exported) one replaces its rows.
    sums="$out/ours_${cond}_$obj.sha256" sum=$(sha256sum "$policy" | cut -d' ' -f1)
    if [ -f "$sums" ] && [ "$(cat "$sums")" != "$sum" ] && [ -f "$csv" ]; then
      echo "$cond $obj: $policy changed since it was audited; auditing it again"
      awk -F, -v o="$obj" -v c="$cond" -v p="$policy" 'NR == 1 || !($1 == o && $2 == c && $4 == p)' "$csv" > "$csv.tmp" && mv "$csv.tmp" "$csv"
    fi
    echo "$sum" > "$sums"
    if [ -f "$csv" ] && awk -F, -v o="$obj" -v c="$cond" -v p="$policy" '$1 == o && $2 == c && $4 == p { f = 1 } END { exit !f }' "$csv"; then
      echo "$cond $obj: in $csv"; continue
    fi
    best=$(awk -F, -v c="$cond" -v o="$obj" '$1 == c && $2 == o { print $3","$4","$5","$6","$7","$8 }' "$best_fixed")
    [ -n "$best" ] || { echo "reward_audit.sh: no best fixed K for $cond $obj in $best_fixed" >&2; exit 2; }
    "$build/tools/reward_audit" --policy "$policy" --object "$obj" --condition "$cond" --episodes "$goals" --jobs "$jobs" \
      --k "$best" --csv "$csv.part" | tail -n 3
    cat "$csv.part" >> "$csv.rows"; rm -f "$csv.part"
    # Whole objects only: the rows of an object land in the CSV together.
    if [ -f "$csv" ]; then tail -n +2 "$csv.rows" >> "$csv"; else mv "$csv.rows" "$csv"; fi
    rm -f "$csv.rows"
  done
done
/usr/bin/python3 "$here/tools/analysis/reward_audit_report.py" "$csv" --out "$out"

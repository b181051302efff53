#!/usr/bin/env bash
# Held-out comparison of the per-object policies (docs/learning.md): for every object and
# condition, 13 goals per mass (52, seeds from 5001: never drawn in training, validation or the
# landscape), the trained policy (policies/<condition>/ours_<object>.bin, greedy) against OIC
# (K uniform over the same bins, fixed per episode) and the best fixed K of the landscape
# (results/landscape/best_fixed_k.csv), on the same goals. Appends to one episode CSV and resumes
# from it (a policy's rows only while its file is unchanged: DIR/ours_<condition>_<object>.sha256);
# then tools/analysis/heldout_report.py writes the summary. Objects without a trained policy are
# skipped (and said so). --policies DIR reads DIR/<condition>/ours_<object>.bin instead (the
# retraining's policies/v3, before it replaces policies/); --conditions picks ideal, real or both;
# --best-fixed FILE takes the best fixed K from another landscape's best_fixed_k.csv.
#   tools/heldout.sh [--goals 13] [--jobs 2] [--only baselines|policies] [--out DIR]
#                    [--policies DIR] [--conditions "ideal real"] [--best-fixed FILE]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
run="${RUN_EPISODES_BIN:-$build/tools/run_episodes}"
out="$here/results/heldout" goals=13 jobs=2 only="" policies="$here/policies" conditions="ideal real"
best_fixed="$here/results/landscape/best_fixed_k.csv"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --goals) goals="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --policies) [ -d "$2" ] || { echo "heldout.sh: --policies: no directory '$2'" >&2; exit 2; }; policies="$(cd "$2" && pwd)"; shift 2 ;;
    --conditions) conditions="$2"; shift 2 ;;
    --best-fixed) [ -f "$2" ] || { echo "heldout.sh: --best-fixed: no file '$2'" >&2; exit 2; }; best_fixed="$2"; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "heldout.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
csv="$out/heldout.csv"
common=(--mass all --episodes "$goals" --seed 5001 --jobs "$jobs" --csv "$csv" --resume)
for cond in $conditions; do
  case "$cond" in ideal|real) ;; *) echo "heldout.sh: unknown condition '$cond' (ideal, real)" >&2; exit 2 ;; esac
  for obj in chair crate laptop monitor stockpot stool; do
    if [ "$only" != policies ]; then
      best=$(awk -F, -v c="$cond" -v o="$obj" '$1 == c && $2 == o { print $3","$4","$5","$6","$7","$8 }' \
        "$best_fixed")
      [ -n "$best" ] || { echo "heldout.sh: no best fixed K for $cond $obj in $best_fixed" >&2; exit 2; }
      "$run" --object "$obj" --condition "$cond" --k-source uniform --method oic "${common[@]}" | tail -n 1 | sed "s|^|$cond $obj oic: |"
      "$run" --object "$obj" --condition "$cond" --k "$best" --method best-fixed "${common[@]}" | tail -n 1 | sed "s|^|$cond $obj best-fixed: |"
    fi
    if [ "$only" != baselines ]; then
      policy="$policies/$cond/ours_$obj.bin"
      if [ -f "$policy" ] && [ -f "${policy%.bin}.manifest" ]; then
        # The rows belong to one policy file: a retrained (or re-exported) one replaces its rows.
        sums="$out/ours_${cond}_$obj.sha256" sum=$(sha256sum "$policy" | cut -d' ' -f1)
        if [ -f "$sums" ] && [ "$(cat "$sums")" != "$sum" ] && [ -f "$csv" ]; then
          echo "$cond $obj ours: $policy changed since its rows were run; running them again"
          awk -F, -v c="$cond" -v o="$obj" 'NR == 1 || !($1 == "ours" && $2 == o && $4 == c)' "$csv" > "$csv.tmp" && mv "$csv.tmp" "$csv"
        fi
        echo "$sum" > "$sums"
        "$run" --object "$obj" --condition "$cond" --policy "$policy" --method ours "${common[@]}" | tail -n 1 | sed "s|^|$cond $obj ours: |"
      else
        echo "$cond $obj ours: no trained policy yet ($policy)"
      fi
    fi
  done
done
/usr/bin/python3 "$here/tools/analysis/heldout_report.py" "$csv" --out "$out"

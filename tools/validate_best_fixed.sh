#!/usr/bin/env bash
# The best fixed K of each object and condition (results/landscape/best_fixed_k.csv) scored on
# the training runs' 8 validation goals (`train --validate-k`), so a learning curve can be read
# against the constant it has to beat (tools/analysis/plot_learning.py draws it). One row per
# condition and object in results/landscape/best_fixed_validation.csv; rows already there are
# kept, so a stopped run resumes. About 15 s of one core per row.
#   tools/validate_best_fixed.sh [--jobs 2] [--conditions "ideal real"]
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
jobs=2 conditions="ideal real"
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --conditions) conditions="$2"; shift 2 ;;
    *) echo "validate_best_fixed.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$build/tools/train" ] || { echo "validate_best_fixed.sh: $build/tools/train not built (tools/setup.sh)" >&2; exit 2; }
best="$here/results/landscape/best_fixed_k.csv"
csv="$here/results/landscape/best_fixed_validation.csv"
[ -f "$csv" ] || echo "condition,object,k_x,k_y,k_z,k_phi,k_theta,k_psi,validation_tracking" > "$csv"
for cond in $conditions; do
  case "$cond" in ideal|real) ;; *) echo "validate_best_fixed.sh: unknown condition '$cond' (ideal, real)" >&2; exit 2 ;; esac
  while IFS=, read -r c obj kx ky kz kp kt ks _; do
    [ "$c" = "$cond" ] || continue
    k="$kx,$ky,$kz,$kp,$kt,$ks"
    if awk -F, -v c="$c" -v o="$obj" -v k="$k" '$1 == c && $2 == o && $3","$4","$5","$6","$7","$8 == k { f = 1 } END { exit !f }' "$csv"; then
      echo "$c $obj: in $csv"; continue
    fi
    line="$("$build/tools/train" --object "$obj" --condition "$c" --jobs "$jobs" --validate-k "$k")"
    echo "$line"
    v="$(sed -n 's/^validation tracking: \([0-9.e+-]*\) m.*/\1/p' <<<"$line")"
    [ -n "$v" ] || { echo "validate_best_fixed.sh: no score from train for $c $obj" >&2; exit 1; }
    echo "$c,$obj,$k,$v" >> "$csv"
  done < <(tail -n +2 "$best")
done
echo "wrote $csv"

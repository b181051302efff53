#!/usr/bin/env bash
# The evaluation protocol, end to end (docs/evaluation.md): every method on the same seeded
# goals (build/tools/evaluate, both cores, resumable from DIR/episodes.csv), the traces of the
# figures, then the report (DIR/report.md: Table I beside the paper's, the carry-only metric,
# per mass, the real condition, internal force and peak torque) and the figures (spread.png,
# k_chair_5kg.png, torque_chair.png); into results/eval (the default), also the README's results
# section. Sets up and builds first.
#   tools/evaluate.sh [--quick] [--jobs 2] [--out DIR] [evaluate flags, e.g. --goals 20]
# A sharded run (several hosts) is the evaluate binary's --shard I/N plus --merge: README.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
case "${1:-}" in -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac  # before the build
[ -n "${DAVIL_SKIP_SETUP:-}" ] || "$here/tools/setup.sh" > /dev/null
out="" quick=0 args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --quick) quick=1; args+=(--quick); shift ;;
    --shard|--merge) echo "evaluate.sh: run build/tools/evaluate $1 directly (README: scale-out)" >&2; exit 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
[ -n "$out" ] || { [ $quick = 1 ] && out="$build/eval-quick" || out="$here/results/eval"; }
"${EVALUATE_BIN:-$build/tools/evaluate}" --out "$out" --traces "${args[@]}"
# Into the committed results: the README's generated results section follows the CSV.
readme=()
[ "$(cd "$out" && pwd)" = "$here/results/eval" ] && readme=(--readme "$here/README.md")
/usr/bin/python3 "$here/tools/analysis/eval_report.py" "$out" "${readme[@]}"
/usr/bin/python3 "$here/tools/analysis/plot_trace.py" "$out/trace_chair.csv" --object chair --k-mass 5 \
  --torque-masses 5,2.5,0.5 --out "$out" --title-suffix " (Ours, ideal)"

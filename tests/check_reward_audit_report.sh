#!/usr/bin/env bash
# tools/analysis/reward_audit_report.py on a fabricated audit CSV: the chair's row holds the
# greedy, sampled and best-fixed returns, tracking, drops and the goals the constant wins; an
# object without rows is "not audited yet".
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
dir="$(mktemp -d)"; trap 'rm -rf "$dir"' EXIT
cat > "$dir/audit.csv" <<'CSV'
object,condition,law,policy,step_bins,source,goals,return,r_object,r_ee,r_progress,r_infeasible,r_internal,r_ema,r_goal,r_drop,tracking_error,drops,infeasible_fraction,return_above_greedy
chair,real,qp,policies/v3/real/ours_chair.bin,0,policy greedy,4,193.1118,105.4967,81.9628,0.8524,0.0000,0.0000,0.2000,5.0000,0.0000,0.008205,0,0.000000,0
chair,real,qp,policies/v3/real/ours_chair.bin,0,policy sampled,4,187.5663,105.2619,82.0270,0.8524,0.0000,0.0000,5.5750,5.0000,0.0000,0.008249,1,0.000000,0
chair,real,qp,policies/v3/real/ours_chair.bin,0,K 25600/25600/25600/2560/2560/2560,4,209.5321,110.6700,93.0700,0.8200,0.0000,0.0000,0.0000,5.0000,0.0000,0.007250,2,0.000000,3
CSV
/usr/bin/python3 "$here/tools/analysis/reward_audit_report.py" "$dir/audit.csv" > /dev/null
want="| chair | 4 | 193.11 / 187.57 / 209.53 | 0.00821 / 0.00725 | 0 / 1 / 2 | 3 of 4 |"
grep -qF "$want" "$dir/summary.md" || { echo "chair row wrong:"; grep chair "$dir/summary.md"; exit 1; }
grep -qF "| crate | - | not audited yet |" "$dir/summary.md" || { echo "crate not marked"; exit 1; }
[ "$(grep -c "not audited yet" "$dir/summary.md")" = 11 ] || { echo "expected 11 objects not audited"; exit 1; }
echo "reward audit report ok"

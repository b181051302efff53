#!/usr/bin/env bash
# The compliance-aware variant (docs/evaluation.md ("A compliance-aware variant")): Ours trained with the
# internal-force reward term on (policies/ppo_compliant_v2.conf: policies/ppo.conf with w_internal = 5), on the chair,
# then run on the evaluation's 100 chair goals x 4 masses (seeds 20001-20100, ideal condition)
# and compared, episode by episode, with Ours, best fixed K and IC from results/eval/episodes.csv.
# Resumable: training (by tools/train_all.sh, the same rule as every policy) continues from its
# checkpoint, the episodes from the CSV.
#   tools/compliant.sh [--jobs 2]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "compliant.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "${DAVIL_SKIP_SETUP:-}" ] || "$here/tools/setup.sh" > /dev/null
cd "$here"
policy=policies/ideal/ours-compliant_chair.bin
# A run writes its .bin before it ends (the exported network, as soon as it is scored): only the
# manifest says it finished.
if [ ! -f "${policy%.bin}.manifest" ]; then
  "$here/tools/train_all.sh" --only ideal/ours-compliant_chair --steps 400000 --until-plateau 0.02
fi
mkdir -p results/compliant
# The rows belong to one policy file: resume only into a CSV that this very file wrote.
sum=$(sha256sum "$policy" | cut -d' ' -f1)
if [ -f results/compliant/episodes.csv ] && [ -f results/compliant/policy.sha256 ] &&
   [ "$(cat results/compliant/policy.sha256)" != "$sum" ]; then
  echo "compliant.sh: results/compliant/episodes.csv was written by another $policy (sha256 differs): move it away to re-run" >&2
  exit 2
fi
echo "$sum" > results/compliant/policy.sha256
"$build/tools/run_episodes" --policy "$policy" --object chair --mass all --episodes 100 --seed 20001 \
  --jobs "$jobs" --csv results/compliant/episodes.csv --resume --method ours-compliant | tail -1
/usr/bin/python3 "$here/tools/analysis/compliant_report.py" results/compliant/episodes.csv results/eval/episodes.csv \
  > results/compliant/summary.md
cat results/compliant/summary.md

#!/usr/bin/env bash
# The stiffness landscape: fixed K on a log grid (translational and rotational scaled together,
# K_rot = K_trans / 10) plus a few off-diagonal mixes, for the QP, the conventional IC and
# ic-osc, every object, 0.5 and 5 kg, both conditions, N goals a cell, in process on both cores.
# Appends to one episode CSV and resumes from it (a killed run loses no finished episode), then
# draws the figures and the summary (best fixed K per object) with tools/analysis/plot_landscape.py.
#   tools/landscape.sh [--out DIR] [--goals N] [--jobs N] [--quick]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
out="$here/results/landscape" goals=5 jobs=2 quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --goals) goals="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --quick) quick=1; shift ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "landscape.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ "${DAVIL_SKIP_SETUP:-0}" = 1 ] || "$here/tools/setup.sh" >/dev/null
mkdir -p "$out"
csv="$out/landscape.csv"

levels=(100 200 400 800 1600 3200 6400 12800 25600 36200 51200 72400 100000)
objects=all masses=0.5,5 conditions=(ideal real) laws=(qp ic ic-osc)
if [ "$quick" = 1 ]; then levels=(200 3200); objects=chair masses=5 conditions=(ideal) goals=1; fi
ks=()
for t in "${levels[@]}"; do r=$((t / 10)); ks+=("$t,$t,$t,$r,$r,$r"); done
# Off-diagonal mixes: stiff translation with soft rotation, the reverse, and a stiff vertical.
[ "$quick" = 1 ] || ks+=("6400,6400,6400,80,80,80" "400,400,400,1280,1280,1280" "1600,1600,6400,160,160,160")

for cond in "${conditions[@]}"; do
  for law in "${laws[@]}"; do
    for k in "${ks[@]}"; do
      method="${law}_k${k//,/-}"
      "$build/tools/run_episodes" --object "$objects" --mass "$masses" --law "$law" --condition "$cond" --k "$k" \
        --episodes "$goals" --seed 101 --jobs "$jobs" --csv "$csv" --resume --method "$method" | tail -n 1 |
        sed "s|^|$cond $method: |"
    done
  done
done
/usr/bin/python3 "$here/tools/analysis/plot_landscape.py" "$csv" --out "$out"

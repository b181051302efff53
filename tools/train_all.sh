#!/bin/bash
# Trains every committed policy (README "Learning"), one after the other on both cores, each
# resumed from its checkpoint when one is there and skipped when its manifest says it finished.
# Safe to kill and re-run (also on another machine from the committed checkpoints).
#   tools/train_all.sh [--steps N] [--only PATTERN]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
train="${TRAIN_BIN:-$build/tools/train}"
steps=50000
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "train_all.sh: unknown flag $1" >&2; exit 2 ;;
  esac
done
[ -x "$train" ] || { echo "train_all.sh: $train not built (run tools/test.sh or cmake --build build)" >&2; exit 2; }
cd "$here"
objects="chair crate laptop monitor stockpot stool"
runs=()
# name condition law extra-flags object
for o in $objects; do runs+=("ideal ours_$o qp - $o"); done
for o in $objects; do runs+=("real ours_$o qp - $o"); done
for o in $objects; do runs+=("ideal ours-no-ema_$o qp --no-ema $o"); done
for o in $objects; do runs+=("ideal rl-ic_$o ic - $o"); done
runs+=("ideal ours_all qp - all" "ideal ours-no-ema_all qp --no-ema all" "ideal rl-ic_all ic - all")
for r in "${runs[@]}"; do
  read -r cond name law extra object <<<"$r"
  [ -n "$only" ] && [[ "$cond/$name" != *$only* ]] && continue
  out="policies/$cond/$name.bin"
  mkdir -p "policies/$cond"
  if [ -f "${out%.bin}.manifest" ] && [ -f "$out" ]; then echo "$out: done"; continue; fi
  args=(--object "$object" --law "$law" --condition "$cond" --steps "$steps" --seed 1 --out "$out")
  [ "$extra" != "-" ] && args+=("$extra")
  [ -f "${out%.bin}.ckpt" ] && args+=(--resume "${out%.bin}.ckpt")
  echo "== build/tools/train ${args[*]}"
  "$train" "${args[@]}"
done

#!/bin/bash
# Trains every policy of the protocol (docs/learning.md): Ours, Ours w/o EMA and RL+IC for the
# six objects and all objects in the ideal condition, and Ours for the six in the real one (27),
# plus the compliance-aware Ours on the chair (--compliant-config, default policies/ppo_compliant_v2.conf)
# and, with --goal-config, "Ours + goal" (our extension: the observation adds the plan's goal) for
# the six objects in both conditions. Each run is
# resumed from its checkpoint when one is there and skipped when its manifest says it finished,
# so the script is safe to kill and re-run, also on another machine from committed checkpoints.
#   tools/train_all.sh [--dest policies] [--steps 50000] [--until-plateau F] [--only PATTERN[,PATTERN]]
#                      [--parallel N] [--sshlogin LOGINS] [--config FILE] [--compliant-config FILE]
#                      [--goal-config FILE]
# --config: the recipe of Ours, Ours w/o EMA and RL+IC (absent: policies/ppo.conf, train's default).
# --parallel N: N runs at a time through GNU parallel, each on (cores / N) threads; the same
#   weights as one at a time (a run's result does not depend on its thread count: tested).
# --sshlogin: passed to GNU parallel (e.g. "2/robot-pc,2/:" for two hosts); every host needs this
#   repository, built, at the same path; each run's files are copied back (--return).
# --until-plateau F: each run stops once validation tracking has not improved by F (env/plateau.h:
#   the config's plateau_window, or the last quarter), --steps being the cap; the same rule for
#   every variant.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
train="${TRAIN_BIN:-$build/tools/train}"
steps=50000 only="" dest=policies parallel_n=1 sshlogin="" plateau=0 config=""
compliant_config=policies/ppo_compliant_v2.conf goal_config=""
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --dest) dest="$2"; shift 2 ;;
    --parallel) parallel_n="$2"; shift 2 ;;
    --sshlogin) sshlogin="$2"; shift 2 ;;
    --until-plateau) plateau="$2"; shift 2 ;;
    --config) config="$2"; shift 2 ;;
    --compliant-config) compliant_config="$2"; shift 2 ;;
    --goal-config) goal_config="$2"; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "train_all.sh: unknown flag $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$parallel_n" =~ ^[1-9][0-9]*$ ]] || { echo "train_all.sh: --parallel must be a whole number >= 1, not '$parallel_n'" >&2; exit 2; }
[ -x "$train" ] || { echo "train_all.sh: $train not built (run tools/test.sh or cmake --build build)" >&2; exit 2; }
cd "$here"
objects="chair crate laptop monitor stockpot stool"
runs=()
# condition name law extra-flags object
for o in $objects; do runs+=("ideal ours_$o qp - $o"); done
for o in $objects; do runs+=("real ours_$o qp - $o"); done
for o in $objects; do runs+=("ideal ours-no-ema_$o qp --no-ema $o"); done
for o in $objects; do runs+=("ideal rl-ic_$o ic - $o"); done
runs+=("ideal ours_all qp - all" "ideal ours-no-ema_all qp --no-ema all" "ideal rl-ic_all ic - all")
runs+=("ideal ours-compliant_chair qp --config=$compliant_config chair")
if [ -n "$goal_config" ]; then
  for c in ideal real; do for o in $objects; do runs+=("$c ours-goal_$o qp --config=$goal_config $o"); done; done
fi
for f in "$config" "$compliant_config" "$goal_config"; do
  [ -z "$f" ] || [ -f "$f" ] || { echo "train_all.sh: no config file '$f'" >&2; exit 2; }
done
threads=$(( $(nproc) / parallel_n )); [ "$threads" -ge 1 ] || threads=1
commands=()
for r in "${runs[@]}"; do
  read -r cond name law extra object <<<"$r"
  if [ -n "$only" ]; then
    hit=""
    IFS=, read -ra pats <<<"$only"
    for p in "${pats[@]}"; do [[ "$cond/$name" == *$p* ]] && hit=1; done
    [ -n "$hit" ] || continue
  fi
  out="$dest/$cond/$name.bin"
  mkdir -p "$dest/$cond"
  if [ -f "${out%.bin}.manifest" ] && [ -f "$out" ]; then echo "$out: done"; continue; fi
  args=(--object "$object" --law "$law" --condition "$cond" --steps "$steps" --seed 1 --out "$out" --jobs "$threads")
  [ "$plateau" != 0 ] && args+=(--until-plateau "$plateau")
  case "$extra" in
    -) [ -n "$config" ] && args+=(--config "$config") ;;
    --config=*) args+=(--config "${extra#--config=}") ;;
    *) args+=("$extra"); [ -n "$config" ] && args+=(--config "$config") ;;
  esac
  [ -f "${out%.bin}.ckpt" ] && args+=(--resume "${out%.bin}.ckpt")
  commands+=("$(printf '%q ' "$train" "${args[@]}")")
done
[ ${#commands[@]} -gt 0 ] || exit 0
if [ "$parallel_n" = 1 ] && [ -z "$sshlogin" ]; then
  for c in "${commands[@]}"; do echo "== $c"; eval "$c"; done
  exit 0
fi
command -v parallel > /dev/null || { echo "train_all.sh: --parallel needs GNU parallel (apt-get install parallel)" >&2; exit 2; }
popts=(--halt soon,fail=1 --line-buffer --tagstring '{=s/.*--out ([^ ]*).*/$1/=}' -j "$parallel_n")
if [ -n "$sshlogin" ]; then
  # Remote hosts run in this path and send the run's four files back.
  popts+=(--sshlogin "$sshlogin" --workdir "$here" --return '{=s/.*--out ([^ ]*)\.bin.*/$1.bin/=}'
          --return '{=s/.*--out ([^ ]*)\.bin.*/$1.manifest/=}' --return '{=s/.*--out ([^ ]*)\.bin.*/$1.log.csv/=}'
          --return '{=s/.*--out ([^ ]*)\.bin.*/$1.ckpt/=}')
fi
printf '%s\n' "${commands[@]}" | parallel "${popts[@]}"

#!/usr/bin/env bash
# The 1 kHz loop against this machine's floors, side by side in one run (docs/measured.md):
#   1. scheduling floor: cyclictest (rt-tests), SCHED_FIFO 80, 1 ms interval, one thread per CPU;
#      the share of wake-ups later than 200 us, 500 us and 1 ms;
#   2. messaging floor: bench/lcm_pingpong, two processes at 1 kHz with ARM_STATE and
#      TORQUE_CMD-sized messages and nothing computed, with and without --rt (CPUs 0 and 1);
#   3. the process group: a 9.7 s crate pick-and-place (tools/launch/pick_place.sh), with and without
#      --rt: sim_server's state->command latency and late ticks, the controller's compute time.
# Then the ratios of the Live-system issue's aims: group p50 <= 1.5x and p99 <= 2x the ping-pong's
# (with --rt), late ticks <= 2x the share of cyclictest wake-ups later than 500 us.
# usage: bench/latency_floor.sh [--seconds 10]   (ports 7862-7864; run on an otherwise idle machine)
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
seconds=10
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0" | cut -c3-; exit 0 ;;
    *) echo "latency_floor.sh: unknown argument $1 (usage: bench/latency_floor.sh [--seconds 10])" >&2; exit 2 ;;
  esac
done
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "latency_floor.sh: --seconds must be a whole number of seconds, got '$seconds'" >&2; exit 2; }
dir="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; rm -rf "$dir"' EXIT
rt_ok=1
chrt -f 1 true 2>/dev/null || { rt_ok=0; echo "latency_floor: SCHED_FIFO not permitted here: the --rt rows run at normal priority"; }

# 1. cyclictest: histogram in 1 us buckets up to 10 ms, one column per CPU.
if command -v cyclictest > /dev/null; then
  cyclictest -m -q -S -p 80 -i 1000 -D "$seconds" -h 10000 > "$dir/cyclic" 2>&1
  read -r ct_total ct200 ct500 ct1000 < <(awk '
    /^[0-9]/ { for (i = 2; i <= NF; ++i) { n += $i; if ($1 > 200) a += $i; if ($1 > 500) b += $i; if ($1 > 1000) c += $i } }
    /Histogram Overflows/ { for (i = 4; i <= NF; ++i) { n += $i; a += $i; b += $i; c += $i } }
    END { printf "%d %.4f %.4f %.4f\n", n, 100 * a / n, 100 * b / n, 100 * c / n }' "$dir/cyclic")
  echo "cyclictest: $ct_total wake-ups: ${ct200} % > 200 us, ${ct500} % > 500 us, ${ct1000} % > 1 ms"
else
  echo "latency_floor: cyclictest not installed (Debian rt-tests; tools/setup.sh installs it)"; ct500=""
fi

# 2. ping-pong, then 3. the group, each without and with --rt.
declare -A p50 p99 late ticks
for mode in plain rt; do
  flags=() pf=() qf=()
  [ $mode = rt ] && flags=(--rt) pf=(--rt --cpu 0) qf=(--rt --cpu 1)
  url="udpm://239.255.76.67:$([ $mode = rt ] && echo 7863 || echo 7862)?ttl=0"
  "$bin/bench/lcm_pingpong" --role pong --lcm-url "$url" --seconds 2 "${qf[@]}" 2> /dev/null &
  line=$("$bin/bench/lcm_pingpong" --role ping --lcm-url "$url" --seconds "$seconds" "${pf[@]}" 2> /dev/null)
  wait
  echo "$mode $line"
  read -r t l a b < <(echo "$line" | sed -n 's/.*: \([0-9]*\) ticks, \([0-9]*\) late.* p50 \([0-9]*\) us, p99 \([0-9]*\) us.*/\1 \2 \3 \4/p')
  ticks[pp_$mode]=$t late[pp_$mode]=$l p50[pp_$mode]=$a p99[pp_$mode]=$b
  DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$bin" "$here/tools/launch/pick_place.sh" --object crate \
    --lcm-url "udpm://239.255.76.67:7864?ttl=0" "${flags[@]}" > "$dir/group_$mode" 2>&1
  grep -E "^tracking error|state->command latency|compute per command" "$dir/group_$mode" | sed "s/^/$mode /"
  read -r t l a b < <(sed -n 's/^sim_server: \([0-9]*\) ticks, \([0-9]*\) late.* p50 \([0-9]*\) us, p99 \([0-9]*\) us.*/\1 \2 \3 \4/p' "$dir/group_$mode")
  ticks[g_$mode]=$t late[g_$mode]=$l p50[g_$mode]=$a p99[g_$mode]=$b
done

echo
printf "%-22s %8s %8s %10s\n" "" "p50 us" "p99 us" "late %"
for k in pp_plain pp_rt g_plain g_rt; do
  name=$(echo $k | sed 's/^pp_/ping-pong /; s/^g_/group /; s/plain/(normal)/; s/rt$/(--rt)/')
  [ -n "${ticks[$k]:-}" ] || { printf "%-22s %s\n" "$name" "(no figures)"; continue; }
  printf "%-22s %8s %8s %10.3f\n" "$name" "${p50[$k]}" "${p99[$k]}" "$(awk -v l="${late[$k]}" -v t="${ticks[$k]}" 'BEGIN { print 100 * l / t }')"
done
[ -n "${ticks[g_rt]:-}" ] && [ -n "${ticks[pp_rt]:-}" ] || exit 1
awk -v g50="${p50[g_rt]}" -v p50="${p50[pp_rt]}" -v g99="${p99[g_rt]}" -v p99="${p99[pp_rt]}" \
    -v gl="${late[g_rt]}" -v gt="${ticks[g_rt]}" -v c="${ct500:-}" 'BEGIN {
  printf "ratios (--rt): p50 group/ping-pong %.2f (aim <= 1.5), p99 %.2f (aim <= 2)", g50 / p50, g99 / p99
  if (c != "" && c > 0) printf ", late ticks / cyclictest > 500 us %.2f (aim <= 2)", 100 * gl / gt / c
  printf "\n" }'

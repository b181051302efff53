#!/usr/bin/env bash
# Starts the process group (sim_server, trajectory, controller) on one LCM URL, waits until each
# reports healthy, runs one pick-and-place episode, prints its tracking error and shuts every
# process down - also on Ctrl-C, and at once if any process dies.
# usage: tools/launch/pick_place.sh [--lockstep] [--object chair] [--mass 1] [--seed 1] [--grasp 0]
#                            [--condition ideal|real] [--mode qp|ic|ic-osc] [--solver dual|slsqp] [--k kx,ky,kz,kr,kp,kyaw]
#                            [--limit-rows paper|braking] [--task-space per-hand|cooperative] [--stiffness-tank on|off] [--posture plan|grasp|start] [--bandwidth auto|off|RAD_S]
#                            [--policy FILE|fixed|uniform] [--lcm-url URL] [--log FILE] [--timeout S] [--rt]
# --policy FILE: the trained stiffness policy served by policy_server (with --lockstep the
# controller waits for each decision, so the run equals run_episodes --policy FILE).
# --condition real: the sim adds joint friction, state noise and one tick of delay (policies/real/).
# --rt: sim_server and controller under SCHED_FIFO with memory locked, pinned to CPUs 0 and 1,
# and (without --log) their 1 kHz traffic on a bus of its own (port + 1000), when this machine
# allows it (else a warning, and the group runs at normal priority on one bus).
# --view: the viewer (build/tools/viewer) in a window beside the group, on the same bus and run
# (needs a display; closing it does not stop the group).
# --group FILE [--hosts NAME=netns:NS|ssh:TARGET|local,...]: the group from a group file (INI:
# each process' host and extra flags, the bus, the options above; docs/groups.md). Flags given
# on the command line override the file's options.
. "$(cd "$(dirname "$0")" && pwd)/signals.sh" "$0" "$@"  # Ctrl-C and kill -INT reach us also when started with &
set -uo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
url="udpm://239.255.76.67:7667?ttl=0"
object=chair mass=1 seed=1 grasp=0 condition=ideal mode=qp solver=dual limit_rows=braking task_space=cooperative stiffness_tank=on posture=plan bandwidth=auto k="" log="" lockstep="" timeout=120 policy= rt=0
fast_url="" group_split=0 group="" hosts="" view=0
for p in sim_server trajectory controller policy_server episode; do eval "host_$p=local hostname_$p=local extra_$p=()"; done
# The group file first, so that the command line's flags override its options.
args=("$@")
for i in "${!args[@]}"; do
  case "${args[$i]}" in
    --group) group="${args[$((i + 1))]:-}" ;;
    --hosts) hosts="${args[$((i + 1))]:-}" ;;
  esac
done
if [ -n "$group" ]; then
  parsed=$(python3 "$here/tools/launch/group_file.py" "$group" --bin "$bin" --hosts "$hosts") || exit 2
  eval "$parsed"
fi
host_lcm_logger="$host_episode"  # the log is taken where the episode tool runs
while [ $# -gt 0 ]; do
  case "$1" in
    --lockstep) lockstep=--lockstep; shift ;;
    --object) object="$2"; shift 2 ;;
    --mass) mass="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --grasp) grasp="$2"; shift 2 ;;
    --condition) condition="$2"; shift 2 ;;
    --mode) mode="$2"; shift 2 ;;
    --solver) solver="$2"; shift 2 ;;
    --limit-rows) limit_rows="$2"; shift 2 ;;
    --task-space) task_space="$2"; shift 2 ;;
    --stiffness-tank) stiffness_tank="$2"; shift 2 ;;
    --posture) posture="$2"; shift 2 ;;
    --bandwidth) bandwidth="$2"; shift 2 ;;
    --k) k="$2"; shift 2 ;;
    --policy) policy="$2"; shift 2 ;;
    --lcm-url) url="$2"; shift 2 ;;
    --log) log="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --rt) rt=1; shift ;;
    --view) view=1; shift ;;
    --group|--hosts) shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | cut -c3-; exit 0 ;;
    *) echo "pick_place.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
. "$here/tools/launch/lcm_url.sh"
# A group over several hosts has had its ttl=1 (and its pair's ttl=0 fast bus) checked by
# group_file.py; everything else stays on this host.
[ "$group_split" = 1 ] || require_local_url "$url" pick_place.sh
[ -z "$fast_url" ] || require_local_url "$fast_url" pick_place.sh

# exec_on HOSTSPEC command...: becomes the command on a group file's host (local, netns:NS,
# ssh:TARGET), so its pid is the process' own (a signal reaches it). Only in a subshell: & or $().
exec_on() {
  local h="$1"; shift
  case "$h" in
    local) exec "$@" ;;
    netns:*) exec ip netns exec "${h#netns:}" "$@" ;;
    ssh:*) exec ssh -tt -o BatchMode=yes "${h#ssh:}" "cd $(printf %q "$here") && exec $(printf '%q ' "$@")" ;;
  esac
}

# A live group on this URL (HEALTH heard) would hear ours and we theirs: refuse, naming it.
if [ -z "${DAVIL_ALLOW_SHARED_BUS:-}" ]; then
  if alive=$(exec_on "$host_episode" "$bin/tools/bus_probe" --lcm-url "$url" --ms 600); then :; else
    if [ -n "$alive" ]; then
      echo "pick_place.sh: another process group is alive on $url: $(echo $alive | tr '\n' ' ')" >&2
      echo "pick_place.sh: choose another URL, e.g. --lcm-url 'udpm://239.255.76.67:$((7668 + RANDOM % 200))?ttl=0' (or stop that group)" >&2
      exit 2
    fi
  fi
fi

pids=() names=() client="" logger_pid=""
cleanup() {
  trap - EXIT INT TERM
  # The episode client too: it is not in pids (the watchdog below must not take its normal end
  # for a crash), but a signal to this script alone must not leave it behind.
  [ -n "$client" ] && kill -TERM "$client" 2>/dev/null
  # The publishers first; the logger only once its file has stopped growing: Debian's
  # lcm-logger 1.3.1 frees what it has queued but not yet written when it is signalled.
  # A signal trapped between a start's fork and its `pids+=` leaves that child out of pids: every
  # background job of this shell is stopped too.
  local j p known
  for j in $(jobs -p); do
    known=0; for p in "${pids[@]}" "$client"; do [ "$p" = "$j" ] && known=1; done
    [ $known = 1 ] || { pids+=("$j"); names+=(unrecorded); }
  done
  for i in "${!pids[@]}"; do [ "${names[$i]}" = lcm-logger ] || kill -TERM "${pids[$i]}" 2>/dev/null; done
  if [ -n "$log" ] && [ -n "$logger_pid" ]; then
    for i in $(seq 50); do  # up to 10 s, for the file to stay the same size for 0.6 s
      s0=$(stat -c %s "$log" 2>/dev/null || echo 0); sleep 0.3
      s1=$(stat -c %s "$log" 2>/dev/null || echo 0); sleep 0.3
      s2=$(stat -c %s "$log" 2>/dev/null || echo 0)
      [ "$s0" = "$s1" ] && [ "$s1" = "$s2" ] && break
    done
    kill -TERM "$logger_pid" 2>/dev/null
  fi
  for i in 1 2 3 4 5 6 7 8 9 10; do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.2
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
}
trap cleanup EXIT
trap 'echo "pick_place.sh: interrupted" >&2; exit 130' INT TERM

start() {  # name command...: on the name's host, with the group file's extra flags
  local name="$1" h x; shift
  names+=("$name")
  h="host_${name//-/_}"; h="${!h:-local}"
  x="extra_${name//-/_}[@]"
  exec_on "$h" "$@" ${!x+"${!x}"} &
  pids+=($!)
}
kflag=()
sim_rt=() ctl_rt=()
if [ "$rt" = 1 ]; then
  if chrt -f 1 true 2>/dev/null; then
    cpus=$(nproc)
    sim_rt=(--rt) ctl_rt=(--rt)
    [ "$cpus" -ge 2 ] && sim_rt+=(--cpu 0) && ctl_rt+=(--cpu 1)
    # The 1 kHz traffic on a bus of its own (the URL's port + 1000), heard only by the sim and
    # the controller: every other listener on a multicast group costs the 1 kHz loop (measured:
    # 3 idle listeners took a sim + controller pair from 43 to 403 late ticks in 10 s). Not with
    # --log: the log must hold every message of one bus.
    if [ -z "$log" ] && [ -z "$fast_url" ]; then
      port=$(echo "$url" | sed -n 's|^udpm://[^:]*:\([0-9]*\).*|\1|p')
      fast_url=$(echo "$url" | sed "s|:$port|:$((port + 1000))|")
    fi
  else
    echo "pick_place.sh: warning: --rt: real-time scheduling is not permitted here (chrt -f fails: run as root or grant CAP_SYS_NICE); running at normal priority" >&2
  fi
fi
[ -n "$fast_url" ] && sim_rt+=(--fast-url "$fast_url") ctl_rt+=(--fast-url "$fast_url")
[ -n "$k" ] && kflag=(--k "$k")
# With a fast bus the main bus carries every 10th state, so a policy decides in step with the
# in-process run only if its period is a multiple of 10 ticks (policy_server checks it too).
if [ -n "${fast_url:-}" ] && [ -n "$policy" ] && [ -f "$policy" ]; then
  prate=$(grep -a -m1 '^rate_hz ' "$policy" | cut -d' ' -f2)
  if [ -n "$prate" ] && ! awk -v r="$prate" 'BEGIN { p = 1000 / r; exit !(p == int(p) && p % 10 == 0) }'; then
    echo "pick_place.sh: policy '$policy' decides at $prate Hz, every $(awk -v r="$prate" 'BEGIN { print 1000 / r }') ticks, but with --rt the main bus carries every 10th state: use a policy whose period is a multiple of 10 ticks (20 or 50 Hz), or run with --log (one bus)" >&2
    exit 2
  fi
fi
# The logger asks for a 4 MB socket buffer and, where this machine allows it, runs under
# SCHED_FIFO: at normal priority on a busy machine it is not scheduled often enough for a
# lockstep burst and the log misses 1-3 % of the messages (the kernel caps the buffer at
# net.core.rmem_max).
logger_rt=()
chrt -f 1 true 2> /dev/null && logger_rt=(chrt -f 20)
if [ -n "$log" ]; then
  start lcm-logger "${logger_rt[@]}" lcm-logger --lcm-url="$url&recv_buf_size=4194304" --quiet --force "$log"
  logger_pid="${pids[-1]}"
fi
# The group's run id: every process gets it and rejects (and counts) messages of any other run,
# so a second group on this URL or a stray publisher cannot drive these arms.
run_id=$(od -An -N8 -tx8 /dev/urandom | tr -d ' \n')
[ "$run_id" = 0000000000000000 ] && run_id=1
echo "pick_place.sh: run id $run_id on $url" >&2
start sim_server "$bin/sim_server/sim_server" --run-id "$run_id" --lcm-url "$url" --object "$object" --mass "$mass" --condition "$condition" $lockstep --timeout-ms 30000 "${sim_rt[@]}"
start trajectory "$bin/trajectory/trajectory" --run-id "$run_id" --lcm-url "$url"
if [ "$view" = 1 ]; then
  if [ -n "${DISPLAY:-}" ]; then
    host_viewer="$host_episode"
    start viewer "$bin/tools/viewer" --run-id "$run_id" --lcm-url "$url" --object "$object" --mass "$mass"
  else
    echo "pick_place.sh: --view: no display (DISPLAY is not set); going on without the viewer (off screen: build/tools/viewer --offscreen --help)" >&2
  fi
fi
await=()
if [ -n "$policy" ] && [ "$policy" != fixed ] && [ "$policy" != uniform ]; then
  [ -f "$policy" ] || { echo "pick_place.sh: policy file '$policy' not found" >&2; exit 2; }
  # Lockstep: the controller waits for the decision due every period (the file's rate_hz).
  rate=$(grep -a -m1 '^rate_hz ' "$policy" | cut -d' ' -f2)
  [ -n "$rate" ] || { echo "pick_place.sh: '$policy' is not a policy file (no rate_hz line)" >&2; exit 2; }
  [ -n "$lockstep" ] && await=(--await-stiffness "$(awk -v r="$rate" 'BEGIN { printf "%d", 1000 / r + 0.5 }')")
fi
# The real condition's sim applies each command a tick late, as libfranka does: the controller
# is told, and its bandwidth cap (auto) follows (docs/controller.md, "The bandwidth cap").
loop_delay=0
[ "$condition" = real ] && loop_delay=1
start controller "$bin/controller/controller" --run-id "$run_id" --lcm-url "$url" --mode "$mode" --solver "$solver" --limit-rows "$limit_rows" --task-space "$task_space" --stiffness-tank "$stiffness_tank" --posture "$posture" --loop-delay-ticks "$loop_delay" --bandwidth "$bandwidth" "${kflag[@]}" "${await[@]}" "${ctl_rt[@]}"
healthy=sim_server,trajectory,controller
if [ -n "$policy" ]; then
  if [ "$policy" = fixed ] || [ "$policy" = uniform ]; then
    start policy_server "$bin/policy_server/policy_server" --run-id "$run_id" --lcm-url "$url" --source "$policy" "${kflag[@]}"
  else
    start policy_server "$bin/policy_server/policy_server" --run-id "$run_id" --lcm-url "$url" --policy "$policy"
  fi
  healthy=$healthy,policy_server
fi

exec_on "$host_episode" "$bin/episode/episode" --run-id "$run_id" --lcm-url "$url" --object "$object" --mass "$mass" --seed "$seed" --grasp "$grasp" \
  --timeout "$timeout" --wait-healthy "$healthy" ${extra_episode[@]+"${extra_episode[@]}"} &
client=$!
# Watchdog. The 1 kHz loop (sim_server, controller) and the logger are essential: if one dies
# before the episode ends, stop everything. trajectory and policy_server are not: the controller
# samples the plan it has and keeps the last K, so the carry goes on; say so once, with the
# command that restarts the process by hand (it rejoins the run by its run id).
declare -A reported=()
while kill -0 "$client" 2>/dev/null; do
  for i in "${!pids[@]}"; do
    kill -0 "${pids[$i]}" 2>/dev/null && continue
    [ "${names[$i]}" = viewer ] && continue  # closed by its user: the group goes on
    [ -n "${reported[$i]:-}" ] && continue
    reported[$i]=1
    wait "${pids[$i]}"; pcode=$?
    # Exit 2 is every tool's refusal of a flag or file (named on its stderr above): the episode
    # cannot run as asked, so stop now rather than at the episode tool's timeout.
    if [ "$pcode" = 2 ]; then
      echo "pick_place.sh: ${names[$i]} refused its flags or file (exit 2, its message is above); stopping the group" >&2
      kill "$client" 2>/dev/null
      exit 2
    fi
    case "${names[$i]}" in
      trajectory|policy_server)
        echo "pick_place.sh: ${names[$i]} exited mid-episode; the controller goes on with the plan and K it has. Restart it by hand with the same flags (--run-id $run_id --lcm-url '$url')" >&2 ;;
      *)
        echo "pick_place.sh: ${names[$i]} exited early; stopping the group (its exit status $pcode)" >&2
        kill "$client" 2>/dev/null
        exit 4 ;;
    esac
  done
  sleep 0.1
done
wait "$client"
code=$?
case $code in
  0) ;;
  5) echo "pick_place.sh: stopped the group: another process publishes this run's ARM_STATE (run id $run_id on $url)" >&2 ;;
  3) echo "pick_place.sh: stopped the group: the episode did not finish in time (the episode tool's timeout, --timeout $timeout)" >&2 ;;
  *) echo "pick_place.sh: stopped the group: the episode tool exited with code $code$([ $code -gt 128 ] && echo " (signal $((code - 128)))")" >&2 ;;
esac
exit $code

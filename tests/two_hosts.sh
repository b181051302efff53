#!/usr/bin/env bash
# Two hosts on this machine: network namespaces "robot PC" (sim_server + controller, their 1 kHz
# traffic on a fast bus routed on the robot's loopback) and "workstation" (trajectory,
# policy_server, the episode tool), joined by a veth pair; the group started from a group file
# (tools/launch/pick_place.sh --group --hosts NAME=netns:NS), the main bus at ttl=1 across the link.
#   two_hosts.sh lockstep  a trained policy's lockstep episode equals the in-process one: torque
#                          digest and tracking error
#   two_hosts.sh rt        a real-time episode across the link places the object; the policy's
#                          decision latency across the link beside the one-host figure
#   two_hosts.sh stop      the launcher across hosts: Ctrl-C mid-carry leaves no process in
#                          either namespace; a second group from the same file is refused while
#                          one runs; the controller (robot PC) killed mid-carry stops the group
#                          (exit 4, named)
#   two_hosts.sh fault SIDE MS  real time, stool at 5 kg: one end of the link (SIDE: robot or
#                          workstation) down for MS ms about 7 s into the episode, then up;
#                          prints what happened
# The namespaces (and with them the veth pair) are removed on every exit. Exit 77 (a CTest skip)
# where namespaces cannot be made (not root, or no ip/netns support). Ports 7964, 8964, 7965.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
what="${1:-lockstep}"
robot="dv_robot_$$" ws="dv_ws_$$" vr="dvr$$" vw="dvw$$"
dir="$(mktemp -d)"
cleanup() {
  pkill -f -- "--lcm-url udpm://239.255.76.67:796[45]" 2> /dev/null
  ip netns del "$robot" 2> /dev/null
  ip netns del "$ws" 2> /dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
if ! ip netns add "$robot" 2> "$dir/err"; then
  echo "two_hosts: skipped: cannot create a network namespace ($(cat "$dir/err")); run as root"
  exit 77
fi
link_up() {
  ip netns add "$ws" &&
  ip link add "$vr" type veth peer name "$vw" &&
  ip link set "$vr" netns "$robot" &&
  ip link set "$vw" netns "$ws" &&
  ip -n "$robot" addr add 10.77.0.1/24 dev "$vr" &&
  ip -n "$ws" addr add 10.77.0.2/24 dev "$vw" &&
  ip -n "$robot" link set lo up && ip -n "$ws" link set lo up &&
  ip -n "$robot" link set "$vr" up &&
  ip -n "$ws" link set "$vw" up &&
  ip -n "$robot" route add 224.0.0.0/4 dev "$vr" &&
  ip -n "$ws" route add 224.0.0.0/4 dev "$vw" &&
  # The robot PC's fast bus never uses the link: its multicast group is routed on loopback.
  ip -n "$robot" link set lo multicast on &&
  ip -n "$robot" route add 239.255.76.68/32 dev lo
}
if ! link_up 2> "$dir/err"; then
  echo "two_hosts: skipped: cannot join the namespaces with a veth pair ($(tr '\n' ' ' < "$dir/err"))"
  exit 77
fi

object=chair mass=1 seed=1 policy="$here/policies/ideal/ours_chair.bin"
[ "$what" = fault ] && object=stool mass=5
cat > "$dir/split.ini" <<EOF
[group]
lcm_url = udpm://239.255.76.67:7964?ttl=1
fast_url = udpm://239.255.76.68:8964?ttl=0
object = $object
mass = $mass
seed = $seed
policy = $policy
[sim_server]
host = robot
[controller]
host = robot
[trajectory]
host = workstation
[policy_server]
host = workstation
[episode]
host = workstation
EOF
hosts="robot=netns:$robot,workstation=netns:$ws"
run() { DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$bin" timeout 150 "$here/tools/launch/pick_place.sh" --group "$dir/split.ini" --hosts "$hosts" "$@"; }
field() { sed -n "s/.*$1 \([0-9a-f.]*\).*/\1/p" "$2" | head -1; }

case "$what" in
  lockstep)
    run --lockstep > "$dir/out" 2>&1
    live=$(sed -n 's/^tracking error: //p' "$dir/out")
    digest=$(field "torque digest" "$dir/out")
    "$bin/tools/run_episodes" --policy "$policy" --object "$object" --mass "$mass" --seed "$seed" --episodes 1 > "$dir/in" 2>&1
    inproc=$(sed -n 's/.*tracking \([0-9.]*\) m.*/\1/p' "$dir/in")
    indigest=$(field "torque digest" "$dir/in")
    echo "across the link: tracking $live m, torque digest $digest; in process: tracking ${inproc} m (4 digits), digest $indigest"
    [ -n "$live" ] && [ -n "$digest" ] || { echo "FAIL: no result across the link"; tail -20 "$dir/out"; exit 1; }
    [ "$digest" = "$indigest" ] || { echo "FAIL: the torques differ from the in-process run"; tail -20 "$dir/out"; exit 1; }
    awk -v a="$live" -v b="$inproc" 'BEGIN { exit !(sprintf("%.4f", a) == b) }' || { echo "FAIL: tracking differs"; exit 1; }
    echo "two hosts lockstep ok"
    ;;
  rt)
    run ${TWO_HOSTS_RT:+--rt} > "$dir/out" 2>&1
    code=$?
    live=$(sed -n 's/^tracking error: //p' "$dir/out")
    grep -q ": placed" "$dir/out" || { echo "FAIL: not placed across the link (exit $code)"; tail -20 "$dir/out"; exit 1; }
    # The policy's decision latency as the controller sees it (state in to STIFFNESS in, on the
    # robot's clock), across the link and then on one host in the same run.
    lat=$(sed -n 's/^controller: policy decisions: //p' "$dir/out")
    [ -n "$lat" ] || { echo "FAIL: no decision latency across the link"; exit 1; }
    DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$bin" timeout 150 "$here/tools/launch/pick_place.sh" --object "$object" --mass "$mass" --seed "$seed" \
      --policy "$policy" --lcm-url "udpm://239.255.76.67:7965?ttl=0" > "$dir/one" 2>&1
    one=$(sed -n 's/^controller: policy decisions: //p' "$dir/one")
    echo "real time, tracking across the link $live m, on one host $(sed -n 's/^tracking error: //p' "$dir/one") m"
    echo "decision latency across the link: $lat"
    echo "decision latency on one host:     ${one:-none}"
    echo "two hosts rt ok"
    ;;
  fault)
    side="${2:?fault needs a side (robot or workstation) and the outage in ms}" ms="${3:?fault needs the outage in ms}"
    case "$side" in robot) ns="$robot" dev="$vr" ;; workstation) ns="$ws" dev="$vw" ;; *) echo "two_hosts.sh: side '$side' is not robot or workstation" >&2; exit 2 ;; esac
    run > "$dir/out" 2>&1 &
    launcher=$!
    # 7 s into the episode: the episode starts once every process is healthy (about 1-2 s).
    for _ in $(seq 200); do grep -q "run id" "$dir/out" 2> /dev/null && break; sleep 0.05; done
    sleep 9
    ip -n "$ns" link set "$dev" down
    sleep "$(awk -v m="$ms" 'BEGIN { print m / 1000 }')"
    ip -n "$ns" link set "$dev" up
    ip -n "$ns" route add 224.0.0.0/4 dev "$dev" 2> /dev/null  # the route went with the link
    wait "$launcher"
    code=$?
    echo "the $side's end of the link down ${ms} ms: launcher exit $code"
    grep -E "^tracking error|: placed|dropped|stopped the group|exited|hold|STIFFNESS|HEALTH|heard again|timeout" "$dir/out" | grep -v "^controller: policy decisions" | head -8
    ;;
  stop)
    left() { for ns in "$robot" "$ws"; do ip netns pids "$ns"; done | wc -l; }
    # In its own session, as a terminal's foreground group would be: Ctrl-C reaches all of it.
    # SIGINT back to its default first: a background job of a script starts with it ignored,
    # and bash cannot trap a signal ignored at its start (a terminal's launcher can).
    DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$bin" setsid python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp(sys.argv[1], sys.argv[1:])' \
      "$here/tools/launch/pick_place.sh" --group "$dir/split.ini" --hosts "$hosts" > "$dir/out" 2>&1 &
    launcher=$!
    for _ in $(seq 200); do grep -q "episode 1: plan" "$dir/out" 2> /dev/null && break; sleep 0.05; done
    sleep 2
    before=$(left)
    kill -INT -- -"$launcher"
    wait "$launcher"
    code=$?
    sleep 0.5
    after=$(left)
    echo "Ctrl-C mid-carry: launcher exit $code, processes in the namespaces $before before, $after after"
    [ "$code" = 130 ] && [ "$before" -ge 5 ] && [ "$after" = 0 ] || { echo "FAIL: Ctrl-C across hosts"; tail "$dir/out"; exit 1; }
    run > "$dir/out" 2>&1 &
    launcher=$!
    for _ in $(seq 200); do grep -q "episode 1: plan" "$dir/out" 2> /dev/null && break; sleep 0.05; done
    sleep 2
    # A second group from the same file while this one runs: refused, naming what it heard
    # across the link, and nothing of it starts.
    rc=0; second=$(run 2>&1) || rc=$?
    echo "a second group on the same URL: exit $rc: $(grep -o 'another process group is alive on [^:]*:[^ ]*' <<<"$second" | head -1)"
    [ "$rc" = 2 ] && grep -q "another process group is alive on udpm://239.255.76.67:7964?ttl=1: .*sim_server" <<<"$second" ||
      { echo "FAIL: a second group across hosts was not refused: $second"; exit 1; }
    ip netns pids "$robot" | while read -r p; do grep -q "controller/controller" "/proc/$p/cmdline" 2> /dev/null && kill -KILL "$p"; done
    wait "$launcher"
    code=$?
    sleep 0.5
    after=$(left)
    echo "controller killed on the robot PC: launcher exit $code ($(grep -o 'controller exited early; stopping the group' "$dir/out")), $after processes left"
    [ "$code" = 4 ] && grep -q "controller exited early; stopping the group" "$dir/out" && [ "$after" = 0 ] || { echo "FAIL: a dying process across hosts"; tail "$dir/out"; exit 1; }
    echo "two hosts stop ok"
    ;;
  *) echo "two_hosts.sh: unknown mode '$what' (lockstep, rt, stop, fault SIDE MS)" >&2; exit 2 ;;
esac

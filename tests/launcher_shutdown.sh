#!/usr/bin/env bash
# tools/launch/pick_place.sh leaves no process behind: (1) interrupted with Ctrl-C (SIGINT to the whole
# process group) mid-episode, (1b) SIGINT and SIGTERM to the launcher alone (a supervisor,
# `timeout`, `kill PID`: only its cleanup trap can stop the children), (2) when one process of
# the group dies (the controller is killed): the launcher stops the rest at once and exits
# non-zero.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
left() { pgrep -f "$1" | grep -v "^$$\$" || true; }
fail() { echo "FAIL: $*"; pkill -f "$2" 2>/dev/null; exit 1; }

url1="udpm://239.255.76.67:7881?ttl=0"
setsid "$here/tools/launch/pick_place.sh" --lcm-url "$url1" --object crate > /dev/null 2>&1 &
launcher=$!
sleep 4
[ -n "$(left "7881")" ] || fail "group did not start" 7881
kill -INT -- -"$launcher"   # Ctrl-C reaches the whole foreground process group
for i in $(seq 50); do [ -z "$(left 7881)" ] && break; sleep 0.1; done
[ -z "$(left "7881")" ] || fail "processes left after Ctrl-C: $(left 7881 | tr '\n' ' ')" 7881
echo "Ctrl-C: no process left"

for sig in INT TERM; do
  url1b="udpm://239.255.76.67:7883?ttl=0"
  setsid "$here/tools/launch/pick_place.sh" --lcm-url "$url1b" --object crate > /dev/null 2>&1 &
  launcher=$!
  sleep 4
  [ -n "$(left "7883")" ] || fail "group did not start" 7883
  kill -"$sig" "$launcher"   # the launcher only: its children hear nothing
  for i in $(seq 50); do [ -z "$(left 7883)" ] && break; sleep 0.1; done
  [ -z "$(left "7883")" ] || fail "processes left after SIG$sig to the launcher: $(left 7883 | tr '\n' ' ')" 7883
  echo "SIG$sig to the launcher alone: no process left"
done

url2="udpm://239.255.76.67:7882?ttl=0"
"$here/tools/launch/pick_place.sh" --lcm-url "$url2" --object crate > /tmp/launcher_$$.log 2>&1 &
launcher=$!
sleep 4
pkill -KILL -f "controller/controller --run-id [0-9a-f]* --lcm-url udpm://239.255.76.67:7882" || fail "no controller to kill" 7882
start=$(date +%s)
wait "$launcher"; code=$?
took=$(( $(date +%s) - start ))
[ "$code" -ne 0 ] || fail "launcher exited 0 after a process died" 7882
[ "$took" -le 5 ] || fail "launcher took ${took}s to notice" 7882
grep -q "controller exited early" /tmp/launcher_$$.log || fail "no message naming the dead process" 7882
sleep 0.5
[ -z "$(left "7882")" ] || fail "processes left after a crash: $(left 7882 | tr '\n' ' ')" 7882
rm -f /tmp/launcher_$$.log
echo "dead process: group stopped (exit $code) in ${took}s, no process left"
echo "launcher shutdown ok"

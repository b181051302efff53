#!/usr/bin/env bash
# tools/launch/pick_place.sh leaves no process behind: (1) interrupted with Ctrl-C (SIGINT to the whole
# process group) mid-episode, (1b) SIGINT and SIGTERM to the launcher alone (a supervisor,
# `timeout`, `kill PID`: only its cleanup trap can stop the children), (2) when one process of
# the group dies (the controller is killed): the launcher stops the rest at once and exits
# non-zero, (3) when policy_server refuses its policy file: exit 2 at once.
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
  # Started with & from this script, as CI and supervisors start it: SIGINT arrives ignored, and
  # only tools/launch/signals.sh lets the launcher's trap see it.
  setsid "$here/tools/launch/pick_place.sh" --lcm-url "$url1b" --object crate > /tmp/launcher_sig_$$.log 2>&1 &
  launcher=$!
  sleep 4
  [ -n "$(left "7883")" ] || fail "group did not start" 7883
  kill -"$sig" "$launcher"   # the launcher only: its children hear nothing
  for i in $(seq 50); do [ -z "$(left 7883)" ] && break; sleep 0.1; done
  [ -z "$(left "7883")" ] || fail "processes left after SIG$sig to the launcher: $(left 7883 | tr '\n' ' ')" 7883
  # Its own trap stopped the group, not the episode's natural end.
  grep -q "pick_place.sh: interrupted" /tmp/launcher_sig_$$.log || fail "SIG$sig to the launcher was not trapped (no 'interrupted' line)" 7883
  rm -f /tmp/launcher_sig_$$.log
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
# (3) A policy file policy_server refuses (truncated) stops the group at once with exit 2 and
# the file named, instead of waiting for the episode tool's timeout.
url3="udpm://239.255.76.67:7884?ttl=0"
trunc="$(mktemp)"; head -c 100000 "$here/policies/ideal/ours_chair.bin" > "$trunc"
start=$(date +%s)
timeout 60 "$here/tools/launch/pick_place.sh" --lcm-url "$url3" --policy "$trunc" > /tmp/launcher_$$.log 2>&1; code=$?
took=$(( $(date +%s) - start ))
[ "$code" = 2 ] || fail "a refused policy file: launcher exit $code, not 2: $(tail -3 /tmp/launcher_$$.log)" 7884
[ "$took" -le 10 ] || fail "a refused policy file: the group took ${took}s to stop" 7884
grep -q "truncated" /tmp/launcher_$$.log || fail "a refused policy file: no message naming why" 7884
grep -qF "$trunc" /tmp/launcher_$$.log || fail "a refused policy file: the file is not named" 7884
sleep 0.5
[ -z "$(left "7884")" ] || fail "processes left after a refused policy file: $(left 7884 | tr '\n' ' ')" 7884
rm -f "$trunc" /tmp/launcher_$$.log
echo "refused policy file: group stopped (exit 2) in ${took}s, no process left"
# (3b) The same for an essential process refusing a flag: exit 2 (a refusal), not 4 (a crash).
for bad in "--mode foo" "--condition wet"; do
  # shellcheck disable=SC2086
  timeout 60 "$here/tools/launch/pick_place.sh" --lcm-url "$url3" $bad > /tmp/launcher_$$.log 2>&1; code=$?
  [ "$code" = 2 ] || fail "$bad: launcher exit $code, not 2: $(tail -3 /tmp/launcher_$$.log)" 7884
  grep -q "refused its flags" /tmp/launcher_$$.log || fail "$bad: no refusal line" 7884
  grep -q "'${bad#* }'" /tmp/launcher_$$.log || fail "$bad: the refused value is not named" 7884
  sleep 0.5
  [ -z "$(left "7884")" ] || fail "processes left after $bad: $(left 7884 | tr '\n' ' ')" 7884
done
rm -f /tmp/launcher_$$.log
echo "refused flags: group stopped (exit 2), the value named, no process left"
echo "launcher shutdown ok"

#!/usr/bin/env bash
# The 10th-state contract: with a fast bus the main bus carries every 10th state, so a policy
# whose period is not a multiple of 10 ticks (40 Hz: 25) would decide at other ticks than in
# process. The launcher refuses the combination at start, and policy_server refuses it on its own
# when wired by hand; a 20 Hz policy on the same wiring keeps running.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
work="$(mktemp -d)"; trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
U="udpm://239.255.76.67:7962?ttl=0" F="udpm://239.255.76.67:8962?ttl=0"
sed 's/^policy_rate_hz = [0-9]*/policy_rate_hz = 40/' "$here/policies/ppo.conf" > "$work/p40.conf"
"$bin/tools/train" --object chair --steps 50 --seed 1 --out "$work/p40.bin" --jobs 1 --config "$work/p40.conf" --eval-every 0 > /dev/null 2>&1
grep -aq '^rate_hz 40' "$work/p40.bin" || { echo "FAIL: the test policy is not 40 Hz"; exit 1; }
if chrt -f 1 true 2> /dev/null; then
  rc=0; out=$(DAVIL_SKIP_SETUP=1 "$here/tools/launch/pick_place.sh" --rt --policy "$work/p40.bin" --lcm-url "$U" 2>&1) || rc=$?
  [ "$rc" = 2 ] && grep -q "decides at 40 Hz, every 25 ticks, but with --rt the main bus carries every 10th state" <<<"$out" ||
    { echo "FAIL: launcher: exit $rc: $out"; exit 1; }
  echo "launcher refuses: ok"
else
  echo "launcher check skipped: --rt (and so the fast bus) is not permitted here"
fi
serve() {  # serve POLICY SECONDS: sim + controller on a fast bus, policy_server on the main one
  timeout $(($2 + 4)) "$bin/sim_server/sim_server" --run-id 77 --lcm-url "$U" --fast-url "$F" --object chair --timeout-ms 20000 > /dev/null 2>&1 &
  timeout $(($2 + 4)) "$bin/controller/controller" --run-id 77 --lcm-url "$U" --fast-url "$F" > /dev/null 2>&1 &
  sleep 0.5
  rc=0; out=$(timeout "$2" "$bin/policy_server/policy_server" --run-id 77 --lcm-url "$U" --policy "$1" 2>&1) || rc=$?
  kill $(jobs -p) 2> /dev/null || true; wait 2> /dev/null || true
}
serve "$work/p40.bin" 10
[ "$rc" = 2 ] && grep -q "this bus carries every 10th state (sim_server --fast-url), and a decision every 25 ticks cannot land on them" <<<"$out" ||
  { echo "FAIL: policy_server with a 40 Hz policy: exit $rc: $out"; exit 1; }
echo "policy_server refuses 40 Hz: ok"
serve "$here/policies/ideal/ours_chair.bin" 4
[ "$rc" = 124 ] || { echo "FAIL: policy_server with a 20 Hz policy stopped (exit $rc): $out"; exit 1; }
echo "decimated bus contract ok"

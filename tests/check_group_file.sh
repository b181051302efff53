#!/usr/bin/env bash
# Group files: the two in tools/launch/groups/ read; each kind of bad file is refused with an error
# naming the file's line: unknown process, unknown key, unknown host, a flag without its value, an
# unknown flag, a launcher flag, two buses on one URL, ttl=1 on one host, a split group without a
# fast bus or with the 1 kHz pair apart, a section given twice.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
dir="$(mktemp -d)"; trap 'rm -rf "$dir"' EXIT
gf() { python3 "$here/tools/launch/group_file.py" "$@" --bin "$bin"; }
fail=0
gf "$here/tools/launch/groups/demo.ini" > /dev/null || { echo "FAIL: demo.ini"; fail=1; }
# Read all of the output before matching: grep -q would close the pipe early (a BrokenPipeError under pipefail).
split_out=$(gf "$here/tools/launch/groups/split.ini" --hosts robot=netns:a,workstation=local) && grep -q "^group_split=1" <<<"$split_out" \
  || { echo "FAIL: split.ini: $split_out"; fail=1; }
base='[group]
lcm_url = udpm://239.255.76.67:7667?ttl=0'
expect() {  # expect NAME "file text" "message part" [--hosts MAP]
  printf '%s\n' "$2" > "$dir/$1.ini"
  out=$(gf "$dir/$1.ini" ${4:+--hosts "$4"} 2>&1); rc=$?
  if [ $rc != 2 ] || ! grep -qF -- "$3" <<<"$out"; then echo "FAIL $1: exit $rc: $out"; fail=1; else echo "ok $1: $out"; fi
}
expect process "$base
[sim_sever]" "$dir/process.ini:3: unknown process 'sim_sever'"
expect key "$base
[controller]
hots = a" "$dir/key.ini:4: unknown key 'hots' in [controller]"
expect host "$base
[trajectory]
host = robot" "$dir/host.ini:4: unknown host 'robot'"
expect value "$base
[sim_server]
flags = --mass" "$dir/value.ini:4: --mass needs a value"
expect value2 "$base
[sim_server]
flags = --mass --rt" "$dir/value2.ini:4: --mass needs a value"
expect flag "$base
[sim_server]
flags = --mas 5" "$dir/flag.ini:4: sim_server has no flag '--mas'"
expect launcher "$base
[controller]
flags = --lcm-url udpm://1.2.3.4:5?ttl=0" "$dir/launcher.ini:4: --lcm-url is the launcher's to set"
expect oneurl "$base
fast_url = udpm://239.255.76.67:7667?ttl=0" "$dir/oneurl.ini:3: fast_url and lcm_url are one URL"
expect ttl '[group]
lcm_url = udpm://239.255.76.67:7667?ttl=1' "$dir/ttl.ini:2: a group on one host keeps exactly ttl=0"
expect nofast '[group]
lcm_url = udpm://239.255.76.67:7667?ttl=1
[trajectory]
host = ws' "$dir/nofast.ini:1: a group over several hosts needs fast_url" ws=netns:x
expect apart '[group]
lcm_url = udpm://239.255.76.67:7667?ttl=1
fast_url = udpm://239.255.76.68:8667?ttl=0
[controller]
host = ws' "$dir/apart.ini:5: sim_server and controller must share a host" ws=netns:x
expect twice "$base
[episode]
[episode]" "$dir/twice.ini:4: [episode] given twice"
expect nogroup "[episode]" "$dir/nogroup.ini:1: no [group] section"
gf /no/such.ini > /dev/null 2>&1; [ $? = 2 ] || { echo "FAIL: a missing file"; fail=1; }
# The launcher passes the error on and starts nothing.
out=$(DAVIL_SKIP_SETUP=1 "$here/tools/launch/pick_place.sh" --group "$dir/host.ini" 2>&1); rc=$?
[ $rc = 2 ] && grep -q "unknown host 'robot'" <<<"$out" || { echo "FAIL: pick_place.sh --group: exit $rc: $out"; fail=1; }
[ $fail = 0 ] && echo "group files ok"
exit $fail

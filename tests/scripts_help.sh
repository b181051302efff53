#!/usr/bin/env bash
# Every shell and Python script's --help prints its usage and exits 0 at once, without side
# effects: no build, no process started, no file written under the build, results or models (not
# policies: a training may be running in the background; nor a file a background job holds open).
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
marker="$(mktemp)"; trap 'rm -f "$marker"' EXIT
sleep 1.1  # mtimes have 1 s resolution on some filesystems
fail=0 n=0
# Every --help runs with this in its environment, and so does anything it starts: what is left
# running afterwards is found by it, not by name (a group another test runs is not ours).
probe="DAVIL_HELP_PROBE=$$"
for f in "$here"/tools/*.sh "$here"/tools/launch/*.sh "$here"/tests/*.sh "$here"/bench/*.sh; do
  case "$(basename "$f")" in lcm_url.sh|signals.sh) continue ;; esac  # sourced, not run
  n=$((n + 1))
  rc=0; out="$(cd /tmp && env "$probe" timeout 30 bash "$f" --help 2>&1 < /dev/null)" || rc=$?
  if [ "$rc" != 0 ] || [ -z "$out" ]; then echo "FAIL ${f#$here/}: rc $rc, output: $(head -c 200 <<<"$out")"; fail=1; fi
  if grep -qE "Built target|Scanning dependencies|Building CXX" <<<"$out"; then echo "FAIL ${f#$here/}: --help started a build"; fail=1; fi
done
for f in "$here"/tools/*.py "$here"/tools/analysis/*.py "$here"/tools/launch/*.py; do
  n=$((n + 1))
  rc=0; out="$(cd /tmp && env "$probe" timeout 30 /usr/bin/python3 "$f" --help 2>&1 < /dev/null)" || rc=$?
  if [ "$rc" != 0 ] || [ -z "$out" ]; then echo "FAIL ${f#$here/}: rc $rc, output: $(head -c 200 <<<"$out")"; fail=1; fi
done
# A file some process still holds open is that process's (every --help has exited by now): a
# training or evaluation running in the background appends to its CSV while the suite runs.
held="$(for fd in /proc/[0-9]*/fd/*; do readlink "$fd" || true; done 2>/dev/null | sort -u)"  # fds vanish as we read
touched="$(find "$build" "$here/results" "$here/models" -newer "$marker" -type f -not -path "$build/Testing/*" 2>/dev/null |
  grep -vxF -f <(printf '%s\n' "$held") | head -5 || true)"
[ -z "$touched" ] || { echo "FAIL: --help wrote files: $touched"; fail=1; }
left=""
for p in /proc/[0-9]*; do
  tr '\0' '\n' < "$p/environ" 2> /dev/null | grep -qx "$probe" && left="$left $(tr '\0' ' ' < "$p/cmdline" 2> /dev/null)"
done
[ -z "$left" ] || { echo "FAIL: a --help left a process running:$left"; fail=1; }
[ "$fail" = 0 ] && echo "scripts_help ok: $n scripts"
exit "$fail"

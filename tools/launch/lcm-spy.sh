#!/usr/bin/env bash
# lcm-spy with this project's message types on the classpath. Debian's /usr/bin/lcm-spy passes
# -Xincgc, which Java 17 refuses, so start lcm.spy.Spy directly.
# usage: tools/launch/lcm-spy.sh [--lcm-url URL]   (default: the demo's bus)
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/../.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
jar="$build/davil_lcmtypes.jar"
[ -f "$jar" ] || { echo "lcm-spy.sh: $jar not found: run tools/setup.sh first" >&2; exit 2; }
url="udpm://239.255.76.67:7667?ttl=0"
if [ "${1:-}" = "--lcm-url" ]; then url="$2"; shift 2; fi
cp="$jar:/usr/share/java/lcm.jar"
[ -f /usr/share/java/jchart2d.jar ] && cp="$cp:/usr/share/java/jchart2d.jar"
exec java -cp "$cp" lcm.spy.Spy --lcm-url="$url" "$@"

#!/usr/bin/env bash
# The whole test suite through CTest (sets up and builds first). Extra arguments go to ctest,
# e.g. tools/test.sh -R ModelAgreement
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/tools/setup.sh"
cd "${DAVIL_BUILD_DIR:-$here/build}"
ctest --output-on-failure --timeout 600 "$@"

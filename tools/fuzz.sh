#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz/: each message type's decode path, each process's
# handlers) for a bounded time on its committed corpus (tests/fuzz/corpus/<target>, real packets
# of a lockstep run). Builds them first with clang into build-fuzz/ (coverage + AddressSanitizer).
#   tools/fuzz.sh [--seconds 20] [--only PATTERN] [--keep-new]   fuzz; exit 1 on a finding
#   tools/fuzz.sh --regressions                                  run the corpus and every past
#                                                                finding once, no fuzzing
# New inputs go to a scratch directory, so the committed corpus changes only with --keep-new
# (then merged, minimised, into it). A finding is saved to tests/fuzz/regressions/<target>/
# and is replayed by every later run, the CTest run included.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds=20 only="" keep="" regress=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --keep-new) keep=1; shift ;;
    --regressions) regress=1; shift ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$seconds" =~ ^[0-9]+$ ]] && [ "$seconds" -ge 1 ] || { echo "fuzz.sh: --seconds must be a whole number >= 1, not '$seconds'" >&2; exit 2; }
cxx=$(command -v clang++-14 || command -v clang++ || true)
[ -n "$cxx" ] && [ -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ] || {
  echo "fuzz.sh: needs clang 14 with libFuzzer (apt-get install clang-14 libfuzzer-14-dev libclang-rt-14-dev; tools/setup.sh installs them)" >&2; exit 2; }
build="${DAVIL_FUZZ_BUILD_DIR:-$here/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC="${cxx/clang++/clang}" CXX="$cxx" cmake -S "$here" -B "$build" -DDAVIL_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" --target fuzz_targets -j"$(nproc)" > "$build/build.log" 2>&1 || { tail -30 "$build/build.log"; exit 1; }
corpus="$here/tests/fuzz/corpus" found="$here/tests/fuzz/regressions"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
fail=0
for bin in "$build"/tests/fuzz/fuzz_*; do
  t=$(basename "$bin")
  [ -n "$only" ] && [[ "$t" != *$only* ]] && continue
  mkdir -p "$scratch/$t" "$found/$t"
  dirs=("$corpus/$t")
  [ -n "$(ls -A "$found/$t" 2>/dev/null)" ] && dirs+=("$found/$t")
  log="$scratch/$t.log"
  if [ -n "$regress" ]; then
    # Every seed and past finding, once each.
    files=()
    for d in "${dirs[@]}"; do for f in "$d"/*; do [ -f "$f" ] && files+=("$f"); done; done
    if "$bin" -runs=0 "${files[@]}" > "$log" 2>&1; then echo "$t: ${#files[@]} inputs replayed, none failed"
    else echo "$t: FAILED on a replayed input"; tail -30 "$log"; fail=1; fi
    continue
  fi
  # -rss_limit_mb: an input that makes a process allocate beyond reason is a finding too.
  if (cd "$scratch" && "$bin" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
        -artifact_prefix="$scratch/$t-" "$scratch/$t" "${dirs[@]}" > "$log" 2>&1); then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    cov=$(grep -o "cov: [0-9]*" "$log" | tail -1)
    echo "$t: ${execs:-?} inputs in ${seconds} s, $cov, no finding"
  else
    echo "$t: FINDING"; grep -E "ERROR|SUMMARY|==.*==|Assertion|terminate" "$log" | head -10
    for a in "$scratch/$t"-*; do [ -f "$a" ] && cp "$a" "$found/$t/" && echo "  saved $found/$t/$(basename "$a") (commit it: it is a regression input now)"; done
    fail=1
  fi
  if [ -n "$keep" ]; then
    "$bin" -merge=1 "$corpus/$t" "$scratch/$t" > /dev/null 2>&1 || true
  fi
done
exit $fail

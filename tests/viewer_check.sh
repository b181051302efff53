#!/usr/bin/env bash
# The viewer against the in-process render, and under a live 1 kHz state stream (under Xvfb):
# - a lockstep run's log drawn at tick 4700 matches render_episode's frame of the same
#   in-process tick (both --bare) within a small pixel difference, and differs from tick 4600's;
# - the log becomes a video (ffmpeg) of the frames asked for;
# - watching a real-time group, it keeps up by dropping states: frames come, the lag behind the
#   newest state stays bounded, memory stays small, and the group's episode is placed.
# Ports 7966, 7967.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
dir="$(mktemp -d)"; trap 'pkill -f -- "udpm://239.255.76.67:796[67]" 2> /dev/null; rm -rf "$dir"' EXIT
command -v xvfb-run > /dev/null || { echo "viewer check skipped: no xvfb-run"; exit 77; }
mkdir -p "$dir/viewer" "$dir/render" "$dir/live"
DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$bin" timeout 150 "$here/tools/launch/pick_place.sh" --lockstep --log "$dir/run.lcmlog" \
  --lcm-url "udpm://239.255.76.67:7966?ttl=0" > "$dir/pp.out" 2>&1 || { echo "FAIL: the lockstep run"; tail "$dir/pp.out"; exit 1; }
xvfb-run -a "$bin/tools/viewer" --log "$dir/run.lcmlog" --offscreen --bare --ticks 4700 --out "$dir/viewer" > /dev/null || exit 1
xvfb-run -a "$bin/tools/render_episode" --bare --ticks 4600,4700 --out "$dir/render" > /dev/null || exit 1
same=$("$bin/tools/png_diff" "$dir/viewer/chair_004700.png" "$dir/render/chair_004700.png") || exit 1
other=$("$bin/tools/png_diff" "$dir/viewer/chair_004700.png" "$dir/render/chair_004600.png") || exit 1
echo "viewer (log, tick 4700) against render_episode tick 4700: $same; against tick 4600: $other"
pct() { sed -n 's/.*differing pixels \([0-9.]*\) %.*/\1/p' <<<"$1"; }
awk -v s="$(pct "$same")" -v o="$(pct "$other")" 'BEGIN { exit !(s < 0.5 && o > 2) }' || { echo "FAIL: frames do not match"; exit 1; }
# The same log into a video, a frame every 1000 ticks, when ffmpeg is there. The log runs on past
# the plan's end until the launcher stops the group (the controller holds the placed object, in
# lockstep at ~2 kHz), so its last tick varies with the machine's load: the frames expected are
# those of the ticks the log holds (0, 1000, ... up to its last ARM_STATE tick).
if command -v ffprobe > /dev/null; then
  xvfb-run -a "$bin/tools/viewer" --log "$dir/run.lcmlog" --offscreen --every 1000 --video "$dir/run.mp4" > /dev/null || exit 1
  n=$(ffprobe -v error -select_streams v:0 -show_entries stream=nb_frames -of csv=p=0 "$dir/run.mp4")
  last=$("$bin/tools/log_info" --log "$dir/run.lcmlog" | sed -n 's/^ARM_STATE .* ticks 0\.\.\([0-9]*\) .*/\1/p')
  [ -n "$last" ] && [ "$last" -ge 9000 ] || { echo "FAIL: the log's ARM_STATE does not cover the episode (last tick '$last')"; exit 1; }
  want=$(( last / 1000 + 1 ))
  echo "video from the log: $n frames (ticks 0..$last: $want expected)"
  [ "$n" = "$want" ] || { echo "FAIL: the video has $n frames, not $want"; exit 1; }
fi

U="udpm://239.255.76.67:7967?ttl=0"
DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$bin" DAVIL_ALLOW_SHARED_BUS=1 timeout 150 "$here/tools/launch/pick_place.sh" --lcm-url "$U" > "$dir/live.out" 2>&1 &
group=$!
sleep 0.5
xvfb-run -a "$bin/tools/viewer" --lcm-url "$U" --offscreen --every 40 --out "$dir/live" --seconds 12 > "$dir/viewer.out" 2>&1
wait $group
cat "$dir/viewer.out"
grep -q ": placed" "$dir/live.out" || { echo "FAIL: the watched group's episode"; tail "$dir/live.out"; exit 1; }
line=$(grep "^viewer:" "$dir/viewer.out")
frames=$(sed -n 's/^viewer: \([0-9]*\) frames.*/\1/p' <<<"$line")
received=$(sed -n 's/.* \([0-9]*\) states received.*/\1/p' <<<"$line")
lag=$(sed -n 's/.*p99 \([0-9.]*\) ms.*/\1/p' <<<"$line")
mem=$(sed -n 's/.*peak memory \([0-9.]*\) MB.*/\1/p' <<<"$line")
echo "live: $frames frames, $received of about 9700 states taken, lag p99 $lag ms, peak memory $mem MB"
awk -v f="$frames" -v r="$received" -v l="$lag" -v m="$mem" 'BEGIN { exit !(f >= 10 && r < 5000 && l < 1500 && m < 500) }' ||
  { echo "FAIL: the viewer did not keep up by dropping states"; exit 1; }
echo "viewer ok"

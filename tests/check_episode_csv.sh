#!/usr/bin/env bash
# run_episodes --csv writes the issue's columns in order, one row per episode, rows that parse
# (Python's csv module), and --resume adds none for episodes already there.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
csv="$dir/e.csv"
"$bin" --object crate --mass 1,5 --episodes 2 --jobs 2 --csv "$csv" > /dev/null
out=$("$bin" --object crate --mass 1,5 --episodes 2 --jobs 2 --csv "$csv" --resume)  # all of it: grep -q would close the pipe early
grep -q "resume: 4 episodes already" <<<"$out"
"$bin" --object crate --mass 1 --episodes 1 --law ic --csv "$csv" > /dev/null
# A row cut off mid-write (a killed run) is dropped before the next run appends.
printf 'qp,crate,1,ideal,9' >> "$csv"
"$bin" --object crate --mass 1 --episodes 1 --seed 3 --csv "$csv" --resume > /dev/null
/usr/bin/python3 - "$csv" <<'PY'
import csv, sys
want = ("method,object,mass,condition,seed,grasp,goal_x,goal_y,goal_z,goal_yaw,waypoint_z,tracking_error,carry_error,"
        "ee_error_l,ee_error_r,max_object_error,success,dropped,infeasible_ticks,max_abs_torque,max_internal_force,wall_s").split(",")
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0][:len(want)] == want, rows[0]
body = rows[1:]
assert len(body) == 6, len(body)
assert [r[0] for r in body] == ["qp"] * 4 + ["ic", "qp"], [r[0] for r in body]
assert sorted((r[2], r[4]) for r in body[:4]) == [("1", "1"), ("1", "2"), ("5", "1"), ("5", "2")]
for r in body:
    assert len(r) == len(rows[0]), r
    vals = [float(x) for x in r[2:3] + r[4:]]
    assert 0 < float(r[11]) < 0.2 and 0 < float(r[12]) < 0.2, r
assert body[5][4] == "3", body[5]
# The joints against their limits: a carry moves every episode's joints (ratio > 0), and these
# ordinary crate carries keep the limits.
jl, js = rows[0].index("joint_limit_excess"), rows[0].index("joint_speed_ratio")
for r in body:
    assert float(r[jl]) == 0.0 and 0.01 < float(r[js]) < 1.0, (r[jl], r[js])
print("episode csv ok: %d rows" % len(body))
PY

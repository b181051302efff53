#!/usr/bin/env python3
"""The fault matrix: one process of a real-time group stalled or killed mid-carry.

Each cell runs tools/launch/pick_place.sh (the stool at 5 kg, real time, the chair policy served by
policy_server, the bus logged) and, 6.5 s into the episode (ARM_STATE tick 6500, read from the
log as it is written), stops one process with SIGSTOP for 300 ms or 2 s and continues it, or
kills it (and, for trajectory and policy_server, restarts it by hand 300 ms later with the same
command line). From the log it measures how far the object moved during the stall from where it
was when the stall began, and the largest joint speed over the stall and the second after it;
from the launcher, the outcome. Writes a Markdown table (--out) and exits 1 if a cell misses its aim:
no false "second publisher"; for sim_server and controller, the object within 1 cm of its pose
at the stall; for the others (whose stall does not stop the carry), tracking within 10 % of the
run without a fault; placed after a stall or a restart; after a kill of sim_server, controller or the episode tool, the group
stopped with the reason named.

usage: tools/analysis/fault_matrix.py [--cells controller:stop300,sim_server:kill,...] [--out FILE] [--port 7890]
"""
import argparse
import os
import re
import signal
import struct
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from lcm_log import events  # noqa: E402  (tools/lcm_log.py: the launcher reads logs with it too)
BUILD = os.environ.get("DAVIL_BUILD_DIR", os.path.join(ROOT, "build"))
PROCESSES = ["sim_server", "controller", "trajectory", "policy_server", "episode"]
FAULTS = ["stop300", "stop2000", "kill"]
RESTARTABLE = {"trajectory", "policy_server"}
LOOP = {"sim_server", "controller"}  # a stall of these stops the carry; of the others it goes on


def arm_state(data):
    """utime, tick, episode, qd (14), object position (3) of an encoded arm_state_t."""
    utime, _, tick, episode = struct.unpack(">qqqq", data[8:40])
    (n,) = struct.unpack(">i", data[48:52])
    if n != 14 or len(data) < 52 + 3 * 14 * 8 + 14 * 8 + 16 + 96 + 1 + 56:
        return None
    qd = struct.unpack(">14d", data[52 + 112:52 + 224])
    obj_at = 52 + 3 * 112 + 112 + 16 + 96 + 1
    pos = struct.unpack(">3d", data[obj_at:obj_at + 24])
    return utime, tick, episode, qd, pos


def pid_of(name, port):
    binary = f"{name}/{name}"
    out = subprocess.run(["pgrep", "-f", f"{binary} .*:{port}\\?"], capture_output=True, text=True).stdout.split()
    return int(out[0]) if out else None


def run_cell(process, fault, port, workdir, baseline):
    url = f"udpm://239.255.76.67:{port}?ttl=0"
    log = os.path.join(workdir, f"{process}_{fault}.lcm")
    cmd = [os.path.join(ROOT, "tools", "launch", "pick_place.sh"), "--object", "stool", "--mass", "5", "--seed", "2",
           "--policy", os.path.join(ROOT, "policies", "ideal", "ours_chair.bin"), "--lcm-url", url, "--log", log,
           "--timeout", "40"]
    env = dict(os.environ, DAVIL_SKIP_SETUP="1")
    out_path = os.path.join(workdir, f"{process}_{fault}.out")
    with open(out_path, "w") as out:
        launcher = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env)
        offset, stall_utime, restarted = 0, None, None
        deadline = time.time() + 60
        while launcher.poll() is None and time.time() < deadline and stall_utime is None:
            time.sleep(0.02)
            if not os.path.exists(log):
                continue
            for offset, ch, data in events(log, offset):
                if ch == "ARM_STATE":
                    s = arm_state(data)
                    if s and s[2] >= 1 and s[1] >= 6500:
                        stall_utime = s[0]
                        break
        if stall_utime is None:
            launcher.kill()
            return {"outcome": "the carry never reached tick 6500", "ok": False}
        pid = pid_of(process, port)
        if pid is None:
            launcher.kill()
            return {"outcome": f"no {process} process found", "ok": False}
        argv = open(f"/proc/{pid}/cmdline", "rb").read().split(b"\0")[:-1]
        t0 = time.time()
        if fault == "kill":
            os.kill(pid, signal.SIGKILL)
            if process in RESTARTABLE:
                time.sleep(0.3)
                restarted = subprocess.Popen([a.decode() for a in argv], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            stall_s = 0.3
        else:
            stall_s = int(fault[4:]) / 1000.0
            os.kill(pid, signal.SIGSTOP)
            time.sleep(stall_s)
            os.kill(pid, signal.SIGCONT)
        try:
            code = launcher.wait(timeout=60)
        except subprocess.TimeoutExpired:
            launcher.kill()
            code = -1
        if restarted:
            restarted.terminate()
            restarted.wait()
    text = open(out_path).read()
    # The object over the stall, against its position when the stall began (after it, the carry
    # moves it on); the joint speeds over the stall and the second after it (the resume).
    p0, moved, qd_max, states = None, 0.0, 0.0, 0
    stall_end = stall_utime + int((stall_s + 0.05) * 1e6)
    end_utime = stall_utime + int((stall_s + 1.0) * 1e6)
    for _, ch, data in events(log):
        if ch != "ARM_STATE":
            continue
        s = arm_state(data)
        if not s or s[2] < 1 or s[0] < stall_utime or s[0] > end_utime:
            continue
        if p0 is None:
            p0 = s[4]
        if s[0] <= stall_end:
            moved = max(moved, sum((a - b) ** 2 for a, b in zip(s[4], p0)) ** 0.5)
        qd_max = max(qd_max, max(abs(v) for v in s[3]))
        states += 1
    placed = bool(re.search(r"seed \d+: placed,", text))
    m = re.search(r"^tracking error: ([0-9.]+)", text, re.M)
    tracking = float(m.group(1)) if m else float("nan")
    false_second = "second ARM_STATE publisher" in text
    reason = re.findall(r"pick_place.sh: (stopped the group: [^\n]*|[a-z_]+ exited early; stopping the group|[a-z_]+ exited mid-episode)", text)
    essential_kill = fault == "kill" and process not in RESTARTABLE
    if essential_kill:
        outcome = "held; group stopped: " + (reason[0] if reason else "no reason printed")
        ok = bool(reason) and not false_second and moved < 0.01
    else:
        outcome = ("placed" if placed else "NOT placed") + (f" ({reason[0]})" if reason and not placed else "")
        # The loop's processes: the arms held while it stalls. The others: the carry goes on
        # (the object moves with the plan), and must track as well as without the fault.
        held = moved < 0.01 if process in LOOP else abs(tracking - baseline) <= 0.1 * baseline
        ok = placed and not false_second and held and code == 0
    if false_second:
        outcome += "; false second publisher"
    return {"outcome": outcome, "moved_mm": 1e3 * moved, "qd_max": qd_max, "states": states, "code": code, "ok": ok,
            "tracking": tracking}


def run_baseline(port, workdir):
    """The same carry without a fault: its tracking error."""
    url = f"udpm://239.255.76.67:{port}?ttl=0"
    cmd = [os.path.join(ROOT, "tools", "launch", "pick_place.sh"), "--object", "stool", "--mass", "5", "--seed", "2",
           "--policy", os.path.join(ROOT, "policies", "ideal", "ours_chair.bin"), "--lcm-url", url, "--timeout", "40"]
    text = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, DAVIL_SKIP_SETUP="1")).stdout
    m = re.search(r"^tracking error: ([0-9.]+)", text, re.M)
    if not m:
        sys.exit("fault_matrix.py: the carry without a fault failed:\n" + text[-2000:])
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", default="", help="comma-separated process:fault (default: every process x stop300, stop2000, kill)")
    ap.add_argument("--out", default="")
    ap.add_argument("--port", type=int, default=7890)
    a = ap.parse_args()
    cells = [c.split(":") for c in a.cells.split(",") if c] or [[p, f] for p in PROCESSES for f in FAULTS]
    for c in cells:
        if len(c) != 2 or c[0] not in PROCESSES or c[1] not in FAULTS:
            sys.exit(f"fault_matrix.py: bad cell '{':'.join(c)}': processes {PROCESSES}, faults {FAULTS}")
    rows, all_ok = [], True
    with tempfile.TemporaryDirectory() as work:
        baseline = run_baseline(a.port, work)
        print(f"without a fault: tracking error {baseline:.6f} m", flush=True)
        for process, fault in cells:
            r = run_cell(process, fault, a.port, work, baseline)
            all_ok &= r["ok"]
            label = {"stop300": "SIGSTOP 300 ms", "stop2000": "SIGSTOP 2 s",
                     "kill": "killed, restarted 300 ms later" if process in RESTARTABLE else "killed"}[fault]
            row = (f"| {process} | {label} | {r['outcome']} | {r.get('moved_mm', float('nan')):.2f} | "
                   f"{r.get('qd_max', float('nan')):.3f} | {r.get('tracking', float('nan')):.6f} | {'yes' if r['ok'] else 'NO'} |")
            print(row, flush=True)
            rows.append(row)
    table = ["| process | fault at tick 6500 | outcome | object moved in the stall (mm) | max joint speed (rad/s) | tracking error (m) | aim met |",
             "|---|---|---|---|---|---|---|"] + rows
    if a.out:
        with open(a.out, "w") as f:
            f.write("# Fault matrix\n\nThe stool at 5 kg, real time, the chair policy; one fault per run at ARM_STATE tick 6500 "
                    "(mid-carry). Object moved: the largest distance of the object from its position at the stall, during the "
                    "stall (a kill: its first 300 ms): sim_server and controller must hold it within 1 cm; a stall of the others "
                    "does not stop the carry, so the object moves on with the plan, and their aim is a tracking error within "
                    f"10 % of the run without a fault ({baseline:.6f} m). Max joint speed: over the stall and the second after it. Made by `tools/analysis/fault_matrix.py "
                    f"--out {a.out}`.\n\n" + "\n".join(table) + "\n")
    print("fault matrix " + ("ok" if all_ok else "FAILED"))
    sys.exit(0 if all_ok else 1)


if __name__ == "__main__":
    main()

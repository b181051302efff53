#!/usr/bin/env python3
"""Seeds the fuzz corpora (tests/fuzz/corpus/) with real packets from an lcm-logger file.

Each decode target gets packets of its type (run id set to the one the node targets use); each node target gets packets of the channels its
process subscribes to, prefixed with the channel byte fuzz_node.cc reads. Up to --per-channel
packets per channel, spread evenly over the log. Files are named by their SHA-1, so seeding
twice adds nothing.

usage: tools/fuzz_corpus.py LOG [--out tests/fuzz/corpus] [--per-channel 40]
"""
import argparse
import hashlib
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lcm_log import events  # noqa: E402

# fuzz_node.cc's kChannels, in order.
CHANNELS = ["ARM_STATE", "TORQUE_CMD", "PLAN", "STIFFNESS", "TASK_REQUEST", "HEALTH",
            "CONTROLLER_STATUS", "CONTROLLER_STATUS_10HZ"]
TYPE_OF = {"ARM_STATE": "arm_state_t", "TORQUE_CMD": "torque_command_t", "PLAN": "plan_t",
           "STIFFNESS": "stiffness_t", "TASK_REQUEST": "task_request_t", "HEALTH": "health_t",
           "CONTROLLER_STATUS": "controller_status_t", "CONTROLLER_STATUS_10HZ": "controller_status_t"}
# What each process subscribes to (its *_node.cc).
NODE_CHANNELS = {"controller": ["ARM_STATE", "PLAN", "STIFFNESS"],
                 "sim": ["TORQUE_CMD", "TASK_REQUEST"],
                 "trajectory": ["TASK_REQUEST", "ARM_STATE"],
                 "policy": ["TASK_REQUEST", "ARM_STATE", "PLAN"]}
# Every seed carries this run id (bytes 16..24 of every type: after the fingerprint and utime),
# the one the node targets are started with (fuzz_node.cc kRunId), so seeds pass the run filter.
RUN_ID = struct.pack(">q", 0x0D0A0F0F0A0D0001)


def read_log(path):
    """Yields (channel, data) of every event of an LCM log file."""
    for _, channel, data in events(path):
        yield channel, data


def write(directory, payload):
    os.makedirs(directory, exist_ok=True)
    name = os.path.join(directory, hashlib.sha1(payload).hexdigest())
    if not os.path.exists(name):
        with open(name, "wb") as f:
            f.write(payload)
        return 1
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("log")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "tests", "fuzz", "corpus"))
    ap.add_argument("--per-channel", type=int, default=40)
    a = ap.parse_args()
    if not os.path.exists(a.log):
        sys.exit(f"fuzz_corpus.py: no log file '{a.log}'")
    by_channel = {}
    for channel, data in read_log(a.log):
        if channel in TYPE_OF:
            by_channel.setdefault(channel, []).append(data)
    added = 0
    for channel, packets in sorted(by_channel.items()):
        step = max(1, len(packets) // a.per_channel)
        chosen = packets[::step][:a.per_channel] + [packets[-1]]
        for p in chosen:
            if len(p) >= 24:
                p = p[:16] + RUN_ID + p[24:]
            added += write(os.path.join(a.out, "fuzz_decode_" + TYPE_OF[channel]), p)
            for node, channels in NODE_CHANNELS.items():
                if channel in channels:
                    added += write(os.path.join(a.out, "fuzz_node_" + node), bytes([CHANNELS.index(channel)]) + p)
    print(f"fuzz_corpus.py: {added} new seeds from {sum(len(v) for v in by_channel.values())} packets "
          f"on {len(by_channel)} channels into {a.out}")


if __name__ == "__main__":
    main()

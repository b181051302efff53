#!/usr/bin/env python3
"""Reads a process-group file (INI, Python's configparser) for tools/launch/pick_place.sh --group.

  group_file.py FILE --bin BUILD_DIR [--hosts NAME=KIND[:TARGET],...]

Prints shell assignments for the launcher, or one error naming the file and line (exit 2).
The file (docs/groups.md; examples in tools/launch/groups/):

  [group]                  # required: the bus, and any of the launcher's own options
  lcm_url = udpm://239.255.76.67:7667?ttl=0
  fast_url = ...           # optional: the sim_server/controller pair's 1 kHz bus
  object = chair           # object mass seed grasp condition mode solver limit_rows task_space stiffness_tank posture bandwidth k policy timeout
  lockstep = true          # lockstep rt: true/false
  [sim_server]             # one section per process: sim_server trajectory controller
  host = robot             #   policy_server episode; host (default local) and extra flags
  flags = --stale-ms 30

A host is `local` (this machine) or a name --hosts maps to netns:NAME (ip netns exec) or
ssh:TARGET (the repository built at the same path there) or local. A group on one host keeps
ttl=0; a group over several must say ttl=1 and give the pair a fast_url with ttl=0 on the
pair's host (their 1 kHz loop must not depend on the link), and put sim_server and controller
on one host.
"""
import argparse
import configparser
import re
import shlex
import subprocess
import sys
from urllib.parse import parse_qs, urlparse

PROCESSES = {  # section -> binary under the build directory
    "sim_server": "sim_server/sim_server",
    "trajectory": "trajectory/trajectory",
    "controller": "controller/controller",
    "policy_server": "policy_server/policy_server",
    "episode": "episode/episode",
}
OPTIONS = {"lcm_url", "fast_url", "object", "mass", "seed", "grasp", "condition", "mode", "solver", "limit_rows", "task_space", "stiffness_tank", "posture", "bandwidth", "k", "policy",
           "timeout", "lockstep", "rt", "log"}
BOOLEANS = {"lockstep", "rt"}
LAUNCHER_FLAGS = {"--lcm-url", "--fast-url", "--run-id", "--lockstep", "--await-stiffness", "--wait-healthy"}


class GroupError(Exception):
    pass


def line_numbers(text):
    """(section, key) -> line, and (section, None) -> line, for the error messages."""
    lines, section = {}, None
    for n, raw in enumerate(text.splitlines(), 1):
        s = raw.strip()
        m = re.match(r"\[([^\]]*)\]", s)
        if m:
            section = m.group(1).strip()
            lines.setdefault((section, None), n)
        elif section and s and s[0] not in "#;" and ("=" in s or ":" in s):
            key = re.split(r"[=:]", s, 1)[0].strip().lower()
            lines.setdefault((section, key), n)
    return lines


def binary_flags(path):
    """The flags a binary's --help lists: name -> takes a value."""
    try:
        out = subprocess.run([path, "--help"], capture_output=True, text=True, timeout=10).stdout
    except OSError as e:
        raise GroupError(f"cannot run {path} --help ({e}): build first (tools/setup.sh)")
    return {m.group(1): m.group(2) is not None for m in re.finditer(r"^  (--[a-z0-9-]+)( <[^>]*>)?$", out, re.M)}


def boolean(value):
    v = value.strip().lower()
    if v in ("true", "yes", "1", "on"):
        return True
    if v in ("false", "no", "0", "off"):
        return False
    raise ValueError(f"'{value}' is not true or false")


def ttl_of(url):
    u = urlparse(url)
    q = parse_qs(u.query, keep_blank_values=True)
    if u.scheme != "udpm" or set(q) != {"ttl"} or len(q["ttl"]) != 1 or not re.fullmatch(r"[0-9]", q["ttl"][0]):
        return None
    return int(q["ttl"][0])


def parse_hosts(spec):
    hosts = {"local": "local"}
    for item in filter(None, (spec or "").split(",")):
        name, sep, target = item.partition("=")
        kind = target.split(":", 1)[0]
        if not sep or not name or kind not in ("netns", "ssh", "local") or (kind != "local" and ":" not in target):
            raise GroupError(f"--hosts: '{item}' is not NAME=netns:NS, NAME=ssh:TARGET or NAME=local")
        hosts[name] = target
    return hosts


def read(path, build, hosts):
    try:
        text = open(path).read()
    except OSError as e:
        raise GroupError(f"{path}: cannot read the group file ({e.strerror})")
    where = line_numbers(text)

    def at(section, key=None):
        return f"{path}:{where.get((section, key), where.get((section, None), 1))}"

    cp = configparser.ConfigParser(inline_comment_prefixes=("#", ";"), strict=True, interpolation=None)
    try:
        cp.read_string(text, source=path)
    except configparser.DuplicateSectionError as e:
        raise GroupError(f"{path}:{e.lineno}: [{e.section}] given twice (one group per file, one section per process)")
    except configparser.DuplicateOptionError as e:
        raise GroupError(f"{path}:{e.lineno}: '{e.option}' given twice in [{e.section}]")
    except configparser.Error as e:
        raise GroupError(f"{path}: not an INI file: {e}".replace("\n", " "))
    if not cp.has_section("group"):
        raise GroupError(f"{path}:1: no [group] section (it names the bus: lcm_url = udpm://...?ttl=0)")
    out = {}
    for key, value in cp.items("group"):
        if key not in OPTIONS:
            raise GroupError(f"{at('group', key)}: unknown key '{key}' in [group] (valid: {', '.join(sorted(OPTIONS))})")
        if value.strip() == "":
            raise GroupError(f"{at('group', key)}: '{key}' has no value")
        if key in BOOLEANS:
            try:
                value = "1" if boolean(value) else ""
            except ValueError as e:
                raise GroupError(f"{at('group', key)}: {key}: {e}")
        out[key] = value.strip()
    if "lcm_url" not in out:
        raise GroupError(f"{at('group')}: [group] needs lcm_url")
    procs = {}
    for section in cp.sections():
        if section == "group":
            continue
        if section not in PROCESSES:
            raise GroupError(f"{at(section)}: unknown process '{section}' (valid: {', '.join(PROCESSES)})")
        host, flags = "local", []
        for key, value in cp.items(section):
            if key == "host":
                host = value.strip()
                if host not in hosts:
                    raise GroupError(f"{at(section, key)}: unknown host '{host}': map it with --hosts {host}=netns:NS|ssh:TARGET|local")
            elif key == "flags":
                try:
                    flags = shlex.split(value)
                except ValueError as e:
                    raise GroupError(f"{at(section, key)}: flags: {e}")
            else:
                raise GroupError(f"{at(section, key)}: unknown key '{key}' in [{section}] (valid: host, flags)")
        known = binary_flags(f"{build}/{PROCESSES[section]}")
        i = 0
        while i < len(flags):
            f = flags[i]
            name = f.split("=", 1)[0]
            if name in LAUNCHER_FLAGS:
                raise GroupError(f"{at(section, 'flags')}: {name} is the launcher's to set (lcm_url, fast_url and lockstep go in [group])")
            if name not in known:
                raise GroupError(f"{at(section, 'flags')}: {section} has no flag '{f}' (see {PROCESSES[section]} --help)")
            if known[name] and "=" not in f:
                if i + 1 >= len(flags) or flags[i + 1].startswith("--"):
                    raise GroupError(f"{at(section, 'flags')}: {f} needs a value")
                i += 1
            i += 1
        procs[section] = (host, flags)
    for p in ("sim_server", "trajectory", "controller", "episode"):
        procs.setdefault(p, ("local", []))
    if "policy" in out:
        procs.setdefault("policy_server", ("local", []))
    elif "policy_server" in procs:
        raise GroupError(f"{at('policy_server')}: [policy_server] without a policy in [group] (policy = FILE, fixed or uniform)")
    targets = {hosts[h] for h, _ in procs.values()}
    ttl = ttl_of(out["lcm_url"])
    split = len(targets) > 1
    if split:
        if ttl != 1:
            raise GroupError(f"{at('group', 'lcm_url')}: a group over {len(targets)} hosts needs lcm_url with exactly ttl=1 (and only that), not '{out['lcm_url']}'")
        if hosts[procs["sim_server"][0]] != hosts[procs["controller"][0]]:
            raise GroupError(f"{at('controller', 'host')}: sim_server and controller must share a host: their 1 kHz loop must not cross a link")
        if "fast_url" not in out:
            raise GroupError(f"{at('group')}: a group over several hosts needs fast_url (ttl=0, routed on the robot host: docs/groups.md), so the 1 kHz pair does not depend on the link")
    elif ttl != 0:
        raise GroupError(f"{at('group', 'lcm_url')}: a group on one host keeps exactly ttl=0 (traffic stays on this host), not '{out['lcm_url']}'")
    if "fast_url" in out:
        if ttl_of(out["fast_url"]) != 0:
            raise GroupError(f"{at('group', 'fast_url')}: fast_url must carry exactly ttl=0 (it never leaves the pair's host), not '{out['fast_url']}'")
        if out["fast_url"] == out["lcm_url"]:
            raise GroupError(f"{at('group', 'fast_url')}: fast_url and lcm_url are one URL: two buses of the group on one URL")
        if "log" in out:
            raise GroupError(f"{at('group', 'log')}: log with a fast_url: a log holds one bus; drop fast_url to log")
    return out, procs, hosts, split


def main():
    ap = argparse.ArgumentParser(description="Reads a process-group file for tools/launch/pick_place.sh --group.")
    ap.add_argument("file")
    ap.add_argument("--bin", required=True, help="the build directory")
    ap.add_argument("--hosts", default="", help="NAME=netns:NS|ssh:TARGET|local,...")
    a = ap.parse_args()
    try:
        out, procs, hosts, split = read(a.file, a.bin, parse_hosts(a.hosts))
    except GroupError as e:
        print(f"pick_place.sh: {e}", file=sys.stderr)
        return 2
    rename = {"lcm_url": "url", "lockstep": "lockstep", "rt": "rt"}
    for key, value in out.items():
        if key == "lockstep":
            value = "--lockstep" if value else ""
        elif key == "rt":
            value = "1" if value else "0"
        print(f"{rename.get(key, key)}={shlex.quote(value)}")
    print(f"group_split={1 if split else 0}")
    for p, (host, flags) in procs.items():
        print(f"host_{p}={shlex.quote(hosts[host])}")
        print(f"hostname_{p}={shlex.quote(host)}")
        print(f"extra_{p}=({' '.join(shlex.quote(f) for f in flags)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Compares two policy files (policy/policy_file.h, format 1): every parameter, and the header line
by line. Provenance that a re-run changes by design (the command's --out path, the wall time)
is reported but does not count; the FNV-1a checksum covers it, so it is not compared.
Exit 0 when the parameters and the rest of the header are identical, 1 when not, 2 on a file
that is not a policy file.
  tools/policy_diff.py A.bin B.bin"""
import struct
import sys

PROVENANCE = ("meta command", "meta wall_s")


def read(path):
    try:
        raw = open(path, "rb").read()
    except OSError as e:
        raise SystemExit("policy_diff: cannot read '%s': %s" % (path, e.strerror))
    if not raw.startswith(b"davil-policy 1\n"):
        print("policy_diff: '%s' is not a DA-VIL policy file of format 1" % path, file=sys.stderr)
        sys.exit(2)
    header, pos = [], 0
    while True:
        end = raw.find(b"\n", pos)
        if end < 0:
            print("policy_diff: '%s': no data line (truncated?)" % path, file=sys.stderr)
            sys.exit(2)
        line = raw[pos:end].decode("utf-8", "replace")
        pos = end + 1
        if line.startswith("data "):
            n = int(line.split()[1])
            break
        header.append(line)
    if len(raw) != pos + 8 * n + 8:
        print("policy_diff: '%s': %d parameter bytes, expected %d (truncated?)" % (path, len(raw) - pos - 8, 8 * n),
              file=sys.stderr)
        sys.exit(2)
    return header, struct.unpack("<%dd" % n, raw[pos:pos + 8 * n])


def main(argv):
    if len(argv) > 1 and argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    (ha, pa), (hb, pb) = read(argv[1]), read(argv[2])
    same = True
    if len(pa) != len(pb):
        print("parameters: %d vs %d values" % (len(pa), len(pb)))
        same = False
    else:
        d = [abs(x - y) for x, y in zip(pa, pb) if struct.pack("<d", x) != struct.pack("<d", y)]
        if d:
            print("parameters: %d of %d differ, largest difference %.3g" % (len(d), len(pa), max(d)))
            same = False
        else:
            print("parameters: all %d identical, bit for bit" % len(pa))
    def keyed(h):
        return {l.split(" ", 2)[0] + " " + l.split(" ", 2)[1] if l.startswith("meta ") else l: l for l in h}
    ka, kb = keyed(ha), keyed(hb)
    for k in sorted(set(ka) | set(kb)):
        if ka.get(k) != kb.get(k):
            tag = "provenance, not compared" if k.startswith(PROVENANCE) else "differs"
            if not k.startswith(PROVENANCE):
                same = False
            print("header (%s): %s | %s" % (tag, ka.get(k, "-"), kb.get(k, "-")))
    print("same policy" if same else "different policies")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))

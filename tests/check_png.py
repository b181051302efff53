#!/usr/bin/env python3
"""Decodes PNG files written by the render tool (stdlib only) and checks they are well formed
8-bit RGB images with real content; with two or more files, that they differ."""
import struct
import sys
import zlib


def decode(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, size = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        assert zlib.crc32(kind + body) == crc, f"{path}: bad CRC in {kind}"
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert (depth, colour) == (8, 2), f"{path}: not 8-bit RGB"
            size = (w, h)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    w, h = size
    assert len(raw) == h * (3 * w + 1), f"{path}: wrong pixel data size"
    pixels = b"".join(raw[r * (3 * w + 1) + 1:(r + 1) * (3 * w + 1)] for r in range(h))
    assert len(set(pixels[::97])) > 20, f"{path}: image is nearly uniform"
    return pixels


images = [decode(p) for p in sys.argv[1:]]
for a, b in zip(images, images[1:]):
    assert a != b, "consecutive frames are identical"
print(f"{len(images)} PNG files ok")

#!/usr/bin/env python3
"""Writes the textured room's images (deterministic, no dependencies):
planks.png, 64x64 RGB: wooden planks with grain; slats.png, 32x8 grey:
horizontal slats (opaque) and gaps (transparent) for the blind's mask."""
import math
import struct
import zlib
from pathlib import Path


def png(path, width, height, channels, rows):
    kind = {1: 0, 3: 2}[channels]
    raw = b"".join(b"\0" + bytes(r) for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, kind, 0, 0, 0))
    data += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    Path(path).write_bytes(data)


here = Path(__file__).parent
planks = []
for y in range(64):
    row = []
    plank = y // 16
    for x in range(64):
        grain = 0.5 + 0.5 * math.sin(0.9 * x + 3.0 * math.sin(0.21 * y + plank) + 5 * plank)
        edge = 0.55 if y % 16 == 0 else 1.0
        r, g, b = (150 + 70 * grain) * edge, (95 + 45 * grain) * edge, (55 + 25 * grain) * edge
        row += [int(r), int(g), int(b)]
    planks.append(row)
png(here / "planks.png", 64, 64, 3, planks)
png(here / "slats.png", 32, 8, 1, [[255 if y % 4 < 2 else 0] * 32 for y in range(8)])

#!/usr/bin/env python3
"""Writes the seeds of the .vol decoder's fuzz corpus (vol_corpus/): one
small grid per encoding the decoder reads. Run from this folder."""
import os
import struct

def header(encoding, res, channels, lo=(0, 0, 0), hi=(1, 1, 1)):
    return b"VOL" + bytes([3]) + struct.pack("<i3ii6f", encoding, *res, channels, *lo, *hi)

os.makedirs("vol_corpus", exist_ok=True)
seeds = {
    "float1.vol": header(1, (2, 3, 2), 1) + struct.pack("<12f", *[i * 0.5 for i in range(12)]),
    "float3.vol": header(1, (2, 2, 1), 3, (-1, -1, -1), (2, 1, 1)) + struct.pack("<12f", *range(12)),
    "uint8.vol": header(3, (3, 2, 2), 1) + bytes(range(0, 240, 20)),
    "directions.vol": header(4, (2, 2, 1), 3) + bytes([0, 0, 255, 255, 128, 64, 30, 200]),
}
for name, data in seeds.items():
    with open(os.path.join("vol_corpus", name), "wb") as f:
        f.write(data)

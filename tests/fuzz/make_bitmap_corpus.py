#!/usr/bin/env python3
"""Writes tiny seed images for the texture decoder's fuzz target into the
directory given (PNG grey/RGB/RGBA, 16-bit PNG, BMP, TGA, Radiance HDR):
one file per format, so mutations start from every decoder's header.
bitmap_corpus/rgb.exr is `bdlc render --method pt --res 3x2 --spp 1`."""
import struct
import sys
import zlib
from pathlib import Path


def png(kind, depth, channels, w=3, h=2):
    rows = b"".join(b"\0" + bytes((x * 40 + y * 90 + c * 7) % 256 for x in range(w) for c in range(channels * depth // 8))
                    for y in range(h))
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, kind, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def bmp(w=3, h=2):
    row = (w * 3 + 3) // 4 * 4
    pixels = b"".join(bytes((x * 50 + y * 30 + c * 9) % 256 for x in range(w) for c in range(3)).ljust(row, b"\0")
                      for y in range(h))
    header = b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
    return header + info + pixels


def tga(w=3, h=2):
    return struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, w, h, 24, 0) + bytes(range(w * h * 3))


def hdr(w=3, h=2):
    return b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w) + bytes([128, 64, 32, 129] * (w * h))


out = Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
for name, data in {"grey.png": png(0, 8, 1), "rgb.png": png(2, 8, 3), "rgba.png": png(6, 8, 4),
                   "rgb16.png": png(2, 16, 3), "rgb.bmp": bmp(), "rgb.tga": tga(), "rgb.hdr": hdr()}.items():
    (out / name).write_bytes(data)

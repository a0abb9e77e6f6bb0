#!/usr/bin/env python3
"""Compares two 8-bit RGBA PNGs (as Facet writes them) pixel by pixel.

usage: compare_png.py A.png B.png TOLERANCE [MAX_FRACTION [MIN_PSNR]]
  Passes when at most MAX_FRACTION of the pixels (default 0) have a channel more than TOLERANCE 8-bit steps
  apart, and the PSNR over the colour channels is at least MIN_PSNR dB (default: not checked).
"""
import math
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if (depth, colour, interlace) != (8, 6, 0):
                sys.exit(f"{path}: only 8-bit RGBA non-interlaced PNGs are read here")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, previous = zlib.decompress(idat), width * 4, [], bytearray(width * 4)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b, c = previous[i], previous[i - 4] if i >= 4 else 0
            if kind == 1: line[i] = (line[i] + a) & 255
            elif kind == 2: line[i] = (line[i] + b) & 255
            elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        previous = line
    return width, height, rows


def main():
    (wa, ha, a), (wb, hb, b), tolerance = read_png(sys.argv[1]), read_png(sys.argv[2]), int(sys.argv[3])
    max_fraction = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
    min_psnr = float(sys.argv[5]) if len(sys.argv) > 5 else None
    if (wa, ha) != (wb, hb):
        sys.exit(f"sizes differ: {wa}x{ha} and {wb}x{hb}")
    worst, over, differing, squared = 0, 0, 0, 0
    for ra, rb in zip(a, b):
        for i in range(0, len(ra), 4):
            d = [abs(ra[i + c] - rb[i + c]) for c in range(4)]
            worst = max(worst, max(d))
            differing += any(d)
            over += max(d) > tolerance
            squared += sum(x * x for x in d[:3])
    mse = squared / (wa * ha * 3)
    psnr = float("inf") if mse == 0 else 10 * math.log10(255 * 255 / mse)
    fraction = over / (wa * ha)
    print(f"{wa}x{ha}: {differing} pixels differ, largest channel difference {worst}/255, {over} beyond {tolerance}/255 "
          f"({fraction:.4%}, allowed {max_fraction:.4%}), PSNR {psnr:.2f} dB" + (f" (needs {min_psnr})" if min_psnr else ""))
    ok = fraction <= max_fraction and (min_psnr is None or psnr >= min_psnr)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

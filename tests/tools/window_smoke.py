#!/usr/bin/env python3
"""Windowed smoke test: facet-triangle presents frames into a real X window under Xvfb, survives a resize,
and a screenshot taken from the X server shows the triangle.

usage: window_smoke.py FACET_TRIANGLE BACKEND
"""
import os
import struct
import subprocess
import sys
import time

from xvfb import virtual_display

BACKGROUND = (20, 20, 26)  # facet-triangle's clear colour (0.08, 0.08, 0.1) in 8 bits


def screenshot(display):
    """Returns (width, height, pixel(x, y) -> (r, g, b)) of the root window, parsed from xwd's output."""
    data = subprocess.run(["xwd", "-root", "-silent", "-display", display], check=True, capture_output=True).stdout
    fields = struct.unpack(">25I", data[:100])
    header_size, width, height = fields[0], fields[4], fields[5]
    byte_order, bits_per_pixel, bytes_per_line = fields[7], fields[11], fields[12]
    masks, ncolors = fields[14:17], fields[19]
    # Xvfb stores 24-bit pixels packed in 3 bytes, with rows still bytes_per_line apart.
    stride = bits_per_pixel // 8
    if stride not in (3, 4):
        sys.exit(f"window_smoke: cannot read a screenshot of {bits_per_pixel} bits per pixel ({fields})")
    pixels = data[header_size + 12 * ncolors:]
    order = "little" if byte_order == 0 else "big"

    def pixel(x, y):
        start = y * bytes_per_line + stride * x
        value = int.from_bytes(pixels[start:start + stride], order)
        return tuple((value & m) >> ((m & -m).bit_length() - 1) for m in masks)

    return width, height, pixel


def main():
    triangle, backend = sys.argv[1], sys.argv[2]
    with virtual_display() as display:
        env = dict(os.environ, DISPLAY=display)
        # 640x480 at first, 800x600 after frame 30: the screenshot is taken well after the resize.
        app = subprocess.Popen([triangle, "--backend", backend, "--seconds", "6", "--resize-at", "30"], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(3.5)
        width, height, pixel = screenshot(display)
        output, _ = app.communicate(timeout=60)
        print(output, end="")
        if app.returncode != 0:
            sys.exit(f"window_smoke: facet-triangle exited with {app.returncode}")
        frames = int(output.rsplit("presented", 1)[1].split()[0])
        if frames < 60:
            sys.exit(f"window_smoke: only {frames} frames were presented")
        # Without a window manager the window sits at the origin; after the resize it is 800x600.
        def close(a, b):
            return all(abs(x - y) <= 3 for x, y in zip(a, b))
        corner, centre, apex = pixel(20, 20), pixel(400, 330), pixel(400, 130)
        print(f"screenshot {width}x{height}: corner {corner}, centre {centre}, below the apex {apex}")
        if not close(corner, BACKGROUND):
            sys.exit(f"window_smoke: the window's corner shows {corner}, not the clear colour {BACKGROUND}")
        if close(centre, BACKGROUND) or sum(centre) < 150:
            sys.exit(f"window_smoke: the window's centre shows {centre}: no triangle")
        if not (apex[0] > 150 and apex[1] < 80 and apex[2] < 80):
            sys.exit(f"window_smoke: below the apex the triangle should be red, not {apex}: wrong orientation or size")
        print(f"window_smoke: {backend} presented {frames} frames, survived a resize, and the screen shows the triangle")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checks facet-tutorial's headless pictures: the cube is there, lit, textured, and the same on both backends.

usage: check_tutorial_image.py OPENGL.png VULKAN.png
  Both: the corners are the clear colour (0.05, 0.06, 0.08) exactly; the cube covers 10-50 % of the
  picture; its pixels hold both checkerboard colours (orange: red well above blue; cream: all channels
  high) and faces lit differently (the darkest 5 % of cream pixels under 85 % of the brightest). The two pictures: at most 0.1 %
  of pixels more than 2/255 apart (compare_png.py's measure).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_png import read_png  # noqa: E402



def srgb(linear):
    return round(255 * (12.92 * linear if linear <= 0.0031308 else 1.055 * linear ** (1 / 2.4) - 0.055))


BACKGROUND = tuple(srgb(c) for c in (0.05, 0.06, 0.08))  # the clear colour, encoded by the sRGB target


def check(path):
    width, height, pixels = read_png(path)
    rgb = lambda x, y: tuple(pixels[y][4 * x:4 * x + 3])  # noqa: E731
    for x, y in ((0, 0), (width - 1, 0), (0, height - 1), (width - 1, height - 1)):
        if max(abs(a - b) for a, b in zip(rgb(x, y), BACKGROUND)) > 1:
            sys.exit(f"{path}: corner ({x}, {y}) is {rgb(x, y)}, not the clear colour {BACKGROUND}")
    cube = [rgb(x, y) for y in range(height) for x in range(width)
            if max(abs(a - b) for a, b in zip(rgb(x, y), BACKGROUND)) > 8]
    coverage = len(cube) / (width * height)
    if not 0.10 <= coverage <= 0.50:
        sys.exit(f"{path}: the cube covers {100 * coverage:.1f} % of the picture, not 10-50 %")
    orange = sum(1 for r, g, b in cube if r > b + 60 and g < r - 40)
    cream = sum(1 for r, g, b in cube if min(r, g, b) > 0.6 * max(r, g, b) and max(r, g, b) > 60)
    if orange < len(cube) // 10 or cream < len(cube) // 10:
        sys.exit(f"{path}: {orange} orange and {cream} cream pixels of {len(cube)}: the checkerboard is missing")
    cream_brightness = sorted(max(p) for p in cube if min(p) > 0.6 * max(p) and max(p) > 60)
    lit, shaded = cream_brightness[-1], cream_brightness[len(cream_brightness) // 20]
    if shaded > 0.85 * lit:
        sys.exit(f"{path}: the cream squares all have brightness {shaded}-{lit}: no face is lit differently")
    print(f"{path}: cube covers {100 * coverage:.1f} %, {orange} orange and {cream} cream pixels")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        check(path)
    compare = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compare_png.py")
    subprocess.run([sys.executable, compare, sys.argv[1], sys.argv[2], "2", "0.001"], check=True)


if __name__ == "__main__":
    main()

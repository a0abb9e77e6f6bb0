#!/usr/bin/env python3
"""Checks the package consumers' default-scene pictures: a scene was drawn (many colours, lit spheres, not one
clear colour), and the two backends drew it alike.

usage: check_default_scene.py OPENGL.png VULKAN.png
"""
import os
import subprocess
import sys

tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools")
sys.path.insert(0, tools)
from compare_png import read_png  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        width, height, rows = read_png(path)
        colours = {bytes(row[i:i + 3]) for row in rows for i in range(0, len(row), 4)}
        brightest = max(max(row[i:i + 3]) for row in rows for i in range(0, len(row), 4))
        if len(colours) < 500 or brightest < 200:
            sys.exit(f"{path}: {len(colours)} colours, brightest channel {brightest}: no lit scene was drawn")
        print(f"{path}: {width}x{height}, {len(colours)} colours")
    subprocess.run([sys.executable, os.path.join(tools, "compare_png.py"), sys.argv[1], sys.argv[2], "2", "0.002",
                    "40"], check=True)


if __name__ == "__main__":
    main()

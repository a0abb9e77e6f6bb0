#!/usr/bin/env python3
"""Checks the package consumers' default-scene pictures: a scene was drawn (many colours, lit spheres, not one
clear colour), and the two backends drew it alike.

usage: check_default_scene.py OPENGL.png VULKAN.png [--ui]
  --ui: the program drew a Dear ImGui window at (4, 4), 200 x 40, over the scene: its title bar is there.
"""
import os
import subprocess
import sys

tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools")
sys.path.insert(0, tools)
from compare_png import read_png  # noqa: E402


TITLE_ACTIVE = (41, 74, 122)  # ImGui's dark style: TitleBgActive (0.16, 0.29, 0.48)


def main():
    if len(sys.argv) not in (3, 4) or (len(sys.argv) == 4 and sys.argv[3] != "--ui"):
        sys.exit(__doc__)
    ui = len(sys.argv) == 4
    for path in sys.argv[1:3]:
        width, height, rows = read_png(path)
        colours = {bytes(row[i:i + 3]) for row in rows for i in range(0, len(row), 4)}
        brightest = max(max(row[i:i + 3]) for row in rows for i in range(0, len(row), 4))
        if len(colours) < 500 or brightest < 200:
            sys.exit(f"{path}: {len(colours)} colours, brightest channel {brightest}: no lit scene was drawn")
        if ui:
            title = tuple(rows[10][4 * 150:4 * 150 + 3])
            if max(abs(a - b) for a, b in zip(title, TITLE_ACTIVE)) > 6:
                sys.exit(f"{path}: (150, 10) is {title}, not the ImGui window's title bar {TITLE_ACTIVE}")
        print(f"{path}: {width}x{height}, {len(colours)} colours" + (", the ImGui window drawn" if ui else ""))
    subprocess.run([sys.executable, os.path.join(tools, "compare_png.py"), sys.argv[1], sys.argv[2], "2", "0.002",
                    "40"], check=True)


if __name__ == "__main__":
    main()

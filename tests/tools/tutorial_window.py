#!/usr/bin/env python3
"""facet-tutorial in a real X window under Xvfb: it presents frames, and the screen shows the cube.

usage: tutorial_window.py FACET_TUTORIAL BACKEND
"""
import os
import subprocess
import sys
import time

from check_tutorial_image import BACKGROUND
from window_smoke import screenshot
from xvfb import virtual_display


def main():
    tutorial, backend = sys.argv[1], sys.argv[2]
    with virtual_display() as display:
        env = dict(os.environ, DISPLAY=display)
        app = subprocess.Popen([tutorial, "--backend", backend, "--frames", "600"], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        # Screenshots until the window shows its background or the program ends. Without a window manager the 800x600
        # window sits at the origin, the cube in its middle.
        corner, centre = BACKGROUND, BACKGROUND
        while app.poll() is None:
            _, _, pixel = screenshot(display)
            corner, centre = pixel(10, 10), pixel(400, 300)
            if max(abs(a - b) for a, b in zip(corner, BACKGROUND)) <= 2:
                break
            time.sleep(0.1)
        output, _ = app.communicate(timeout=90)
        print(output, end="")
        print(f"screenshot: corner {corner}, centre {centre}")
        if app.returncode != 0:
            sys.exit(f"tutorial_window: facet-tutorial exited with {app.returncode}")
        if max(abs(a - b) for a, b in zip(corner, BACKGROUND)) > 2:
            sys.exit(f"tutorial_window: the window's corner shows {corner}, not the clear colour {BACKGROUND}")
        if max(abs(a - b) for a, b in zip(centre, BACKGROUND)) <= 8:
            sys.exit(f"tutorial_window: the window's centre shows {centre}: no cube")
        if "presented 600 frames" not in output:
            sys.exit("tutorial_window: facet-tutorial did not present its 600 frames")


if __name__ == "__main__":
    main()

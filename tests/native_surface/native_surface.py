#!/usr/bin/env python3
"""Facet presenting into a window it did not make (a NativeSurface), under Xvfb: the application's window shows
Facet's frames.

usage: native_surface.py FACET_NATIVE_SURFACE_APP BACKEND
"""
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from window_smoke import screenshot  # noqa: E402
from xvfb import virtual_display  # noqa: E402

CLEAR = (51, 153, 77)  # the app's clear colour (0.2, 0.6, 0.3), written as it is into a UNORM image


def main():
    app_path, backend = sys.argv[1], sys.argv[2]
    with virtual_display() as display:
        env = dict(os.environ, DISPLAY=display)
        app = subprocess.Popen([app_path, backend, "400"], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
        seen = None
        deadline = time.time() + 60
        while app.poll() is None and time.time() < deadline:
            _, _, pixel = screenshot(display)
            seen = pixel(160, 120)
            if all(abs(a - b) <= 2 for a, b in zip(seen, CLEAR)):
                break
            time.sleep(0.1)
        output, _ = app.communicate(timeout=60)
        print(output, end="")
        if app.returncode != 0:
            sys.exit(f"native_surface: the app exited with {app.returncode}")
        if "presented 400 frames" not in output:
            sys.exit("native_surface: the app did not present its 400 frames")
        if seen is None or not all(abs(a - b) <= 2 for a, b in zip(seen, CLEAR)):
            sys.exit(f"native_surface: the window shows {seen}, not the clear colour {CLEAR}")
        print(f"native_surface: {backend}: the application's window shows Facet's frames {seen}")


if __name__ == "__main__":
    main()

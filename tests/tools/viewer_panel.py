#!/usr/bin/env python3
"""facet-viewer's panel in a real X window under Xvfb: a corrupt model "dropped" onto the window (--then-load,
which takes the drop's path) leaves the scene as it was and shows the loader's message in the panel; with
--load MODEL, a valid one replaces the scene and the panel says so. Saves the screenshot
(docs/images/viewer-panel.png is one).

usage: viewer_panel.py FACET_VIEWER BACKEND OUT.png [--load MODEL]
"""
import os
import sys
import tempfile

from png_writer import write_png
from window_smoke import screenshot
from xvfb import start_until_idle, virtual_display

WIDTH, HEIGHT = 960, 540
TITLE_ACTIVE = (41, 74, 122)  # ImGui's dark style: TitleBgActive (0.16, 0.29, 0.48), written unencoded
ERROR_TEXT = (255, 115, 102)  # the panel's error colour (1, 0.45, 0.4)
DONE_TEXT = (153, 230, 153)  # the panel's colour for what went well (0.6, 0.9, 0.6)


def near(a, b, tolerance):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def main():
    viewer, backend, out = sys.argv[1], sys.argv[2], sys.argv[3]
    model = sys.argv[5] if len(sys.argv) == 6 and sys.argv[4] == "--load" else None
    with tempfile.TemporaryDirectory() as folder, virtual_display() as display:
        corrupt = os.path.join(folder, "corrupt.glb")
        with open(corrupt, "wb") as f:
            f.write(b"glTF\x02\x00\x00\x00" + b"\xff" * 40)
        dropped = model or corrupt
        env = dict(os.environ, DISPLAY=display)
        app, output = start_until_idle([viewer, "--backend", backend, "--size", f"{WIDTH}x{HEIGHT}", "--seconds",
                                        "60", "--then-load", dropped], env, "viewer_panel")
        width, height, pixel = screenshot(display)
        app.terminate()
        rest, _ = app.communicate(timeout=30)
        log = "".join(output) + rest
        print(log, end="")
        write_png(out, WIDTH, HEIGHT, pixel)
        print(f"viewer_panel: wrote {out}")

        # Without a window manager the window sits at the origin; the panel is at its top left.
        title = pixel(300, 16)
        if not near(title, TITLE_ACTIVE, 6):
            sys.exit(f"viewer_panel: the panel's title bar shows {title}, not {TITLE_ACTIVE}: no panel")
        colour, what = (DONE_TEXT, "the loaded message") if model else (ERROR_TEXT, "the loader's error")
        shown = sum(1 for y in range(0, 200) for x in range(0, 340) if near(pixel(x, y), colour, 40))
        if shown < 30:
            sys.exit(f"viewer_panel: {shown} pixels of {what}'s colour in the panel: it is not shown")
        if model:
            if "loaded " + model not in log:
                sys.exit(f"viewer_panel: the viewer did not load {model}")
            print(f"viewer_panel: {backend}: the dropped model replaced the scene and the panel says so")
            return
        if "corrupt.glb" not in log:
            sys.exit("viewer_panel: the loader's message about corrupt.glb is not in the viewer's output")
        if "loaded " + corrupt in log:
            sys.exit("viewer_panel: the corrupt file was loaded")
        errors = shown
        # The default scene is still drawn beside the panel.
        colours = {pixel(x, y) for y in range(100, 500, 4) for x in range(400, 940, 4)}
        if len(colours) < 200:
            sys.exit(f"viewer_panel: {len(colours)} colours beside the panel: the scene is gone")
        print(f"viewer_panel: {backend}: the panel shows the load error ({errors} pixels), the scene stays "
              f"({len(colours)} colours)")


if __name__ == "__main__":
    main()

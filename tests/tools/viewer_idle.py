#!/usr/bin/env python3
"""The windowed viewer renders on demand: under Xvfb, with no input, it draws its first frame and then
nothing, and its CPU time stays low. Prints the frames drawn and the CPU share over the idle seconds.

usage: viewer_idle.py FACET_VIEWER BACKEND
"""
import os
import re
import sys
import time

from xvfb import start_until_idle, virtual_display

IDLE_SECONDS = 5.0


def cpu_seconds(pid):
    """User plus system time of a process: fields 14 and 15 of /proc/PID/stat (12 and 13 after its name)."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main():
    viewer, backend = sys.argv[1], sys.argv[2]
    with virtual_display() as display:
        env = dict(os.environ, DISPLAY=display)
        # Startup (device, shaders, the first frame) is not idle time: measure from the idle report on.
        app, output = start_until_idle([viewer, "--backend", backend, "--size", "320x180", "--seconds", "60"], env,
                                       "viewer_idle")
        before = cpu_seconds(app.pid)
        time.sleep(IDLE_SECONDS)
        cpu = cpu_seconds(app.pid) - before
        app.terminate()
        rest, _ = app.communicate(timeout=30)
        output.append(rest)
        text = "".join(output)
        drawn = [int(m) for m in re.findall(r"idle after (\d+) frames", text)]
        final = re.search(r"drew (\d+) frames", text)
        print(text, end="")
        print(f"viewer_idle: {backend}: {cpu:.3f} s of CPU in {IDLE_SECONDS:.0f} idle seconds "
              f"({100 * cpu / IDLE_SECONDS:.1f}% of one core)")
        frames = int(final.group(1)) if final else drawn[-1]
        if frames != drawn[0]:
            sys.exit(f"viewer_idle: {frames - drawn[0]} frames drawn while nothing changed")
        print(f"viewer_idle: {backend}: {drawn[0]} frame(s) drawn at startup, none while idle")


if __name__ == "__main__":
    main()

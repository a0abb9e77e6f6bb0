"""A virtual X display for the windowed tests."""
import contextlib
import subprocess
import sys


@contextlib.contextmanager
def virtual_display():
    """Runs Xvfb for the duration of the block and yields its display name (":N"). Xvfb picks a free display
    number itself and writes it once it accepts clients, so tests running in parallel cannot collide."""
    server = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        number = server.stdout.readline().strip()
        if not number:
            sys.exit("Xvfb did not start")
        yield f":{number}"
    finally:
        server.terminate()
        server.wait()

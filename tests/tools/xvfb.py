"""A virtual X display for the windowed tests, and the viewer started on it."""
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


def start_until_idle(command, env, who):
    """Starts `command` (facet-viewer) and reads its output until it reports that it went idle. Returns the process,
    still running, and the lines read; exits naming `who` when the viewer ends without going idle."""
    app = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    output = []
    for line in app.stdout:
        output.append(line)
        if "idle after" in line:
            return app, output
    sys.exit(f"{who}: the viewer never went idle:\n" + "".join(output))

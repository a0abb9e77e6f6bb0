#!/usr/bin/env python3
"""Runs a command on a virtual X display of its own and exits with the command's status.

usage: run_in_xvfb.py COMMAND [ARGS...]
"""
import os
import subprocess
import sys

from xvfb import virtual_display


def main():
    with virtual_display() as display:
        sys.exit(subprocess.run(sys.argv[1:], env={**os.environ, "DISPLAY": display}).returncode)


if __name__ == "__main__":
    main()

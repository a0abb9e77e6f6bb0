#!/usr/bin/env python3
"""Keeps docs/tutorial.md true to the code: every C++, GLSL and CMake block in it must be cut from a file.

usage: check_tutorial_snippets.py TUTORIAL.md SOURCE_ROOT
  A code block follows a line `<!-- from PATH -->` (PATH relative to SOURCE_ROOT) and must occur in that
  file verbatim, line for line; a ```cpp, ```glsl or ```cmake block without one fails. Shell blocks are
  commands to type and need no source.
"""
import re
import sys

CHECKED = {"cpp", "c++", "glsl", "cmake"}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    tutorial, root = sys.argv[1], sys.argv[2]
    lines = open(tutorial, encoding="utf-8").read().split("\n")
    failures, checked, source, i = [], 0, None, 0
    while i < len(lines):
        marker = re.fullmatch(r"<!-- from (\S+) -->", lines[i].strip())
        if marker:
            source = marker.group(1)
        fence = re.fullmatch(r"```(\S*)", lines[i].strip())
        if fence:
            language, start = fence.group(1), i + 1
            end = start
            while end < len(lines) and lines[end].strip() != "```":
                end += 1
            block = lines[start:end]
            if source:
                text = open(f"{root}/{source}", encoding="utf-8").read().split("\n")
                if not any(text[k:k + len(block)] == block for k in range(len(text) - len(block) + 1)):
                    failures.append(f"{tutorial}:{start}: this block is not in {source} as written")
                checked += 1
            elif language in CHECKED:
                failures.append(f"{tutorial}:{start}: a {language} block without '<!-- from PATH -->' before it")
            source, i = None, end + 1
            continue
        i += 1
    for failure in failures:
        print(failure)
    if failures:
        sys.exit(1)
    if checked == 0:
        sys.exit(f"{tutorial}: no snippets found")
    print(f"{tutorial}: {checked} snippets found in their sources")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""A still frame of an HTML replay (aiauv-sim view, docs/replay.md) as a PNG, taken by headless
Chromium with the network off: the docs' pictures are made with it.

    scripts/replay_still.py PAGE.html OUT.png --time T [--size 800x450] [--view 'follow&zoom=3']

--view adds page parameters (docs/replay.md, "Page parameters"). Exit 0 written, 1 the page
logged an error or the browser failed, 2 bad arguments.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from headless_chromium import Browser, BrowserError  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("page")
    ap.add_argument("output")
    ap.add_argument("--time", type=float, required=True, help="simulated time, s")
    ap.add_argument("--size", default="800x450", help="WIDTHxHEIGHT in pixels")
    ap.add_argument("--view", default="", help="more page parameters, e.g. 'follow&zoom=3'")
    a = ap.parse_args()
    try:
        w, h = (int(v) for v in a.size.split("x"))
    except ValueError:
        ap.error("--size must be WIDTHxHEIGHT")
    if not os.path.isfile(a.page):
        ap.error("no such page: " + a.page)
    # aa=1: antialiased even in a software WebGL (docs/replay.md, "Page parameters")
    url = "file://%s#t=%r&size=%dx%d&aa=1%s" % (os.path.abspath(a.page), a.time, w, h,
                                          "&" + a.view if a.view else "")
    try:
        with Browser(w, h) as b:
            b.open(url)
            png = b.screenshot()
            problems = b.problems()
    except BrowserError as e:
        print("replay_still.py: %s" % e, file=sys.stderr)
        return 1
    if problems:
        print("replay_still.py: the page reported: %s" % problems, file=sys.stderr)
        return 1
    with open(a.output, "wb") as f:
        f.write(png)
    return 0


if __name__ == "__main__":
    sys.exit(main())

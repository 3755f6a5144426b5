#!/usr/bin/env python3
"""Frame rate of an HTML replay in headless Chromium (docs/replay.md, "Performance"): plays the
page for SECONDS with requestAnimationFrame and prints the frame intervals it measured (the
page's #bench mode). Software WebGL (SwiftShader) on the CPU, so the number depends on the
machine's load: quote medians of several runs and say whether the machine was shared.

    bench/replay_fps.py PAGE.html [--seconds 5] [--size 960x540] [--repetitions 3]
"""
import argparse
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from headless_chromium import Browser  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--size", default="960x540")
    ap.add_argument("--repetitions", type=int, default=3)
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    results = []
    with Browser(w, h) as b:
        for _ in range(a.repetitions):
            b.open("file://%s#bench=%g&speed=5&size=%dx%d" % (os.path.abspath(a.page), a.seconds, w, h))
            deadline = time.time() + a.seconds + 60
            while time.time() < deadline:
                probe = json.loads(b.evaluate("(document.getElementById('aiauv-probe')||{}).textContent||'{}'"))
                if "bench" in probe:
                    break
                time.sleep(0.25)
            bench = probe.get("bench")
            if not bench:
                print("no result from the page", file=sys.stderr)
                return 1
            results.append(bench)
            print("frames %d  fps %.1f  median %.2f ms  p95 %.2f ms  max %.1f ms" % (
                bench["frames"], bench["fps"], bench["median_ms"], bench["p95_ms"], bench["max_ms"]))
        problems = b.problems()
    print("median over %d repetitions: fps %.1f, frame interval median %.2f ms, p95 %.2f ms (%s, %dx%d)" % (
        len(results), statistics.median(r["fps"] for r in results),
        statistics.median(r["median_ms"] for r in results), statistics.median(r["p95_ms"] for r in results),
        os.path.basename(a.page), w, h))
    if problems:
        print("page problems: %s" % problems, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Frame rate of an HTML replay in headless Chromium (docs/replay.md, "Performance"): plays the
page for SECONDS with requestAnimationFrame and prints the frame intervals it measured (the
page's #bench mode, after two seconds of warm-up) and the CPU time the browser's processes spent per frame. Software WebGL
(SwiftShader) on the CPU, so the frame rate depends on the machine's load: quote medians of
several repetitions, the load, and --baseline, which measures a page that only clears a WebGL
canvas of the same size each frame in the same browser, alternating with the replay (what the
browser can do at all under that load).

    bench/replay_fps.py PAGE.html [--seconds 5] [--size 960x540] [--repetitions 3] [--baseline]
                        [--view 'follow&zoom=2']
"""
import argparse
import json
import os
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from headless_chromium import Browser  # noqa: E402

# The baseline: a WebGL canvas cleared to a changing colour every frame, nothing drawn, with
# the replay's #bench protocol (two seconds of warm-up, then the intervals as JSON in #aiauv-probe).
BASELINE = """<!doctype html><html><head><meta charset="utf-8"><title>baseline</title></head>
<body style="margin:0;overflow:hidden"><canvas id="c" width="%d" height="%d"></canvas><script>
var gl = document.getElementById('c').getContext('webgl', { antialias: false });
var seconds = Number((/bench=([0-9.]+)/.exec(location.hash) || [0, 5])[1]);
var frames = [], last = null, start = null;
window.aiauvReplay = { benchFrames: function () { return start !== null && last >= start ? frames.length : -1; } };
function tick(ts) {
  gl.clearColor(0.06, 0.12, (ts %% 1000) / 1000, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  if (start === null) start = ts + 2000;  // the replay's warm-up, likewise
  if (last !== null && ts >= start) frames.push(ts - last);
  last = ts;
  if (ts - start < 1000 * seconds || !frames.length) { requestAnimationFrame(tick); return; }
  var f = frames.slice().sort(function (a, b) { return a - b; });
  var mean = frames.reduce(function (s, x) { return s + x; }, 0) / f.length;
  var el = document.createElement('pre');
  el.id = 'aiauv-probe';
  el.textContent = JSON.stringify({ bench: { frames: f.length, mean_ms: mean, fps: 1000 / mean,
    median_ms: f[f.length >> 1], p95_ms: f[Math.floor(f.length * 0.95)], max_ms: f[f.length - 1] } });
  document.body.appendChild(el);
}
requestAnimationFrame(tick);
</script></body></html>
"""


def process_cpu_ms(root):
    """CPU time (user + system) of a process and all its descendants, ms (Linux /proc)."""
    tick = os.sysconf("SC_CLK_TCK")
    children, cpu = {}, {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % name) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        pid = int(name)
        children.setdefault(int(fields[1]), []).append(pid)
        cpu[pid] = (int(fields[11]) + int(fields[12])) * 1000.0 / tick
    total, todo = 0.0, [root]
    while todo:
        pid = todo.pop()
        total += cpu.get(pid, 0.0)
        todo += children.get(pid, [])
    return total


def measure(browser, url, seconds):
    """The page's #bench result, with the browser's CPU time per frame over the measured frames
    (from the end of the page's warm-up on)."""
    browser.open(url)
    deadline = time.time() + seconds + 60
    cpu0 = frames0 = None
    while time.time() < deadline:
        if cpu0 is None and os.path.isdir("/proc"):
            frames = browser.evaluate("window.aiauvReplay && window.aiauvReplay.benchFrames ? "
                                      "window.aiauvReplay.benchFrames() : -1")
            if frames is not None and frames >= 0:
                frames0, cpu0 = frames, process_cpu_ms(browser.proc.pid)
        probe = json.loads(browser.evaluate(
            "(document.getElementById('aiauv-probe')||{}).textContent||'{}'"))
        if "bench" in probe:
            bench = probe["bench"]
            if cpu0 is not None and bench["frames"] > frames0:
                bench["cpu_ms_per_frame"] = ((process_cpu_ms(browser.proc.pid) - cpu0) /
                                             (bench["frames"] - frames0))
            return bench
        time.sleep(0.02 if cpu0 is None else 0.25)
    return None


def report(name, results, w, h):
    cpu = [r["cpu_ms_per_frame"] for r in results if "cpu_ms_per_frame" in r]
    print("%s: median over %d repetitions: fps %.1f, frame interval median %.2f ms, p95 %.2f ms%s "
          "(%dx%d)" % (name, len(results), statistics.median(r["fps"] for r in results),
                      statistics.median(r["median_ms"] for r in results),
                      statistics.median(r["p95_ms"] for r in results),
                      ", browser CPU %.1f ms per frame" % statistics.median(cpu) if cpu else "", w, h))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--size", default="960x540")
    ap.add_argument("--repetitions", type=int, default=3)
    ap.add_argument("--view", default="", help="more page parameters, e.g. 'follow&zoom=2'")
    ap.add_argument("--baseline", action="store_true",
                    help="also measure a page that only clears a WebGL canvas, alternately")
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    pages = [("replay", "file://%s#bench=%g&speed=5&size=%dx%d%s" % (
        os.path.abspath(a.page), a.seconds, w, h, "&" + a.view if a.view else ""))]
    work = tempfile.mkdtemp(prefix="aiauv-replay-fps-")
    if a.baseline:
        path = os.path.join(work, "baseline.html")
        with open(path, "w") as f:
            f.write(BASELINE % (w, h))
        pages.append(("baseline", "file://%s#bench=%g" % (path, a.seconds)))
    results = {name: [] for name, _ in pages}
    with Browser(w, h) as b:
        if not os.path.isdir("/proc"):
            print("no /proc: no CPU times", file=sys.stderr)
        for _ in range(a.repetitions):
            for name, url in pages:
                bench = measure(b, url, a.seconds)
                if not bench:
                    print("no result from the %s page" % name, file=sys.stderr)
                    return 1
                results[name].append(bench)
                print("%-8s frames %d  fps %.1f  median %.2f ms  p95 %.2f ms  max %.1f ms  CPU %s ms/frame"
                      "  load %.1f" % (name, bench["frames"], bench["fps"], bench["median_ms"],
                                       bench["p95_ms"], bench["max_ms"],
                                       "%.1f" % bench["cpu_ms_per_frame"] if "cpu_ms_per_frame" in bench else "-",
                                       os.getloadavg()[0]))
        problems = b.problems()
    for name, _ in pages:
        report(os.path.basename(a.page) if name == "replay" else "baseline", results[name], w, h)
    for f in os.listdir(work):
        os.remove(os.path.join(work, f))
    os.rmdir(work)
    if problems:
        print("page problems: %s" % problems, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

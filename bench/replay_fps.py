#!/usr/bin/env python3
"""Frame rate of HTML replays in headless Chromium (docs/replay.md, "Performance"): plays each
page for SECONDS with requestAnimationFrame and prints the frame intervals it measured (the
page's #bench mode, after two seconds of warm-up: frames measured, median, p95 and max interval)
and the CPU time the browser's processes spent per frame. Software WebGL (SwiftShader) on the CPU,
so the frame rate depends on the machine's load: quote medians of several repetitions, the load,
and --baseline, which measures a page that only clears a WebGL canvas of the same size each frame
in the same browser (what the browser can do at all under that load). Several pages (e.g. the
same run exported by two builds, or one page with different parameters: PAGE.html#hud=0) are
measured alternately, one repetition of each in turn.

--profile adds a run of each page in its profile mode per repetition (#bench&profile: every part
of a frame timed in the page, its drawing waited for) and prints the median and mean ms per part;
--threads prints the browser's CPU time per frame by process and thread (the GPU process's
SwiftShader and compositor threads, the page's main thread, ...), from /proc.

    bench/replay_fps.py PAGE.html[#PARAMETERS] [MORE.html ...] [--seconds 5] [--size 960x540]
                        [--repetitions 3] [--baseline] [--profile] [--threads]
                        [--view 'follow&zoom=2']
"""
import argparse
import json
import os
import re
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


def process_tree(root):
    """Every process below root (root included) with its threads' CPU times (user + system), ms,
    from Linux /proc: {pid: (process type, {thread id: (thread name, ms)})}."""
    tick = os.sysconf("SC_CLK_TCK")
    children, out = {}, {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % name) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        children.setdefault(int(fields[1]), []).append(int(name))
    todo = [root]
    while todo:
        pid = todo.pop()
        todo += children.get(pid, [])
        try:
            with open("/proc/%d/cmdline" % pid, "rb") as f:  # a child's may be one string
                kind = re.search(rb"--type=([^\0 ]+)", f.read())
            kind = kind.group(1).decode() if kind else "browser"
            threads = {}
            for tid in os.listdir("/proc/%d/task" % pid):
                with open("/proc/%d/task/%s/stat" % (pid, tid)) as f:
                    text = f.read()
                fields = text.rsplit(")", 1)[1].split()
                threads[tid] = (text[text.index("(") + 1:text.rindex(")")],
                                (int(fields[11]) + int(fields[12])) * 1000.0 / tick)
        except (OSError, ValueError):
            continue
        out[pid] = (kind, threads)
    return out


def cpu_by_thread(before, after):
    """CPU ms spent between two process_tree snapshots, per 'process type/thread name'."""
    out = {}
    for pid, (kind, threads) in after.items():
        old = before.get(pid, (kind, {}))[1]
        for tid, (name, ms) in threads.items():
            key = "%s/%s" % (kind, name)
            out[key] = out.get(key, 0.0) + ms - old.get(tid, (name, 0.0))[1]
    return out


def measure(browser, url, seconds):
    """The page's #bench result, with the browser's CPU time per frame over the measured frames
    (from the end of the page's warm-up on), in total and per process and thread."""
    browser.open(url)
    deadline = time.time() + seconds + 60
    tree0 = frames0 = None
    while time.time() < deadline:
        if tree0 is None and os.path.isdir("/proc"):
            frames = browser.evaluate("window.aiauvReplay && window.aiauvReplay.benchFrames ? "
                                      "window.aiauvReplay.benchFrames() : -1")
            if frames is not None and frames >= 0:
                frames0, tree0 = frames, process_tree(browser.proc.pid)
        probe = json.loads(browser.evaluate(
            "(document.getElementById('aiauv-probe')||{}).textContent||'{}'"))
        if "bench" in probe:
            bench = probe["bench"]
            if tree0 is not None and bench["frames"] > frames0:
                n = bench["frames"] - frames0
                spent = cpu_by_thread(tree0, process_tree(browser.proc.pid))
                bench["cpu_ms_per_frame"] = sum(spent.values()) / n
                bench["threads_ms_per_frame"] = {k: v / n for k, v in spent.items()}
            return bench
        time.sleep(0.02 if tree0 is None else 0.25)
    return None


def median(values):
    return statistics.median(values) if values else float("nan")


def report(name, results, w, h):
    cpu = [r["cpu_ms_per_frame"] for r in results if "cpu_ms_per_frame" in r]
    print("%s: median over %d repetitions: fps %.1f, frame interval median %.2f ms, p95 %.2f ms, "
          "%d frames measured in all%s (%dx%d)" % (
              name, len(results), median([r["fps"] for r in results]),
              median([r["median_ms"] for r in results]), median([r["p95_ms"] for r in results]),
              sum(r["frames"] for r in results),
              ", browser CPU %.1f ms per frame" % median(cpu) if cpu else "", w, h))


def report_table(title, names, rows):
    """rows: [(label, [cell per name])]"""
    width = max([len(label) for label, _ in rows] + [len(title)])
    print("%-*s  %s" % (width, title, "  ".join("%24s" % n[-24:] for n in names)))
    for label, cells in rows:
        print("%-*s  %s" % (width, label, "  ".join("%24s" % c for c in cells)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("pages", nargs="+", metavar="PAGE.html")
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--size", default="960x540")
    ap.add_argument("--repetitions", type=int, default=3)
    ap.add_argument("--view", default="", help="more page parameters, e.g. 'follow&zoom=2'")
    ap.add_argument("--baseline", action="store_true",
                    help="also measure a page that only clears a WebGL canvas, alternately")
    ap.add_argument("--profile", action="store_true",
                    help="also run each page in its profile mode: ms per part of a frame")
    ap.add_argument("--threads", action="store_true",
                    help="print the browser's CPU time per frame by process and thread")
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    names = [os.path.basename(p) for p in a.pages]
    if len(set(names)) < len(names):
        names = [os.path.join(os.path.basename(os.path.dirname(os.path.abspath(p))),
                              os.path.basename(p)) for p in a.pages]
    pages = []
    for name, page in zip(names, a.pages):
        page, _, extra = page.partition("#")  # PAGE.html#hud=0: more parameters for this page
        url = "file://%s#bench=%g&speed=5&size=%dx%d%s%s" % (
            os.path.abspath(page), a.seconds, w, h, "&" + a.view if a.view else "",
            "&" + extra if extra else "")
        pages.append((name, url, False))
        if a.profile:
            pages.append((name, url + "&profile", True))
    work = tempfile.mkdtemp(prefix="aiauv-replay-fps-")
    if a.baseline:
        path = os.path.join(work, "baseline.html")
        with open(path, "w") as f:
            f.write(BASELINE % (w, h))
        pages.append(("baseline", "file://%s#bench=%g" % (path, a.seconds), False))
    results = {(name, profiled): [] for name, _, profiled in pages}
    with Browser(w, h) as b:
        if not os.path.isdir("/proc"):
            print("no /proc: no CPU times", file=sys.stderr)
        for _ in range(a.repetitions):
            for name, url, profiled in pages:
                bench = measure(b, url, a.seconds)
                if not bench:
                    print("no result from %s" % url, file=sys.stderr)
                    return 1
                results[(name, profiled)].append(bench)
                print("%-24s %s frames %d  fps %.1f  median %.2f ms  p95 %.2f ms  max %.1f ms  "
                      "CPU %s ms/frame  load %.1f" % (
                          name[-24:], "profile" if profiled else "       ", bench["frames"],
                          bench["fps"], bench["median_ms"], bench["p95_ms"], bench["max_ms"],
                          "%.1f" % bench["cpu_ms_per_frame"] if "cpu_ms_per_frame" in bench else "-",
                          os.getloadavg()[0]))
        problems = b.problems()
    shown = [n for n in names] + (["baseline"] if a.baseline else [])
    for name in shown:
        report(name, results[(name, False)], w, h)
    if a.profile:
        parts = []
        for name in names:
            for r in results[(name, True)]:
                parts += [p for p in r.get("parts", {}) if p not in parts]
        rows = []
        for part in parts + ["(sum)"]:
            cells = []
            for name in names:
                runs = [r["parts"] for r in results[(name, True)] if "parts" in r]
                if part == "(sum)":
                    med = [sum(p[q]["median_ms"] for q in p) for p in runs]
                    mean = [sum(p[q]["mean_ms"] for q in p) for p in runs]
                else:
                    med = [p[part]["median_ms"] for p in runs if part in p]
                    mean = [p[part]["mean_ms"] for p in runs if part in p]
                cells.append("%.2f (mean %.2f)" % (median(med), median(mean)) if med else "-")
            rows.append((part, cells))
        print("frame work measured in the page (profile mode), ms per frame: median of the "
              "repetitions' medians (and of their means)")
        report_table("part", names, rows)
    if a.threads:
        keys = {}
        for name in shown:
            for r in results[(name, False)]:
                for k, v in r.get("threads_ms_per_frame", {}).items():
                    keys[k] = max(keys.get(k, 0.0), v)
        rows = []
        for k in sorted(keys, key=lambda k: -keys[k]):
            if keys[k] < 0.05:
                continue
            rows.append((k, ["%.2f" % median([r["threads_ms_per_frame"].get(k, 0.0)
                                               for r in results[(name, False)]
                                               if "threads_ms_per_frame" in r])
                             for name in shown]))
        print("browser CPU per frame by process/thread, ms (median of the repetitions)")
        report_table("process/thread", shown, rows)
    for f in os.listdir(work):
        os.remove(os.path.join(work, f))
    os.rmdir(work)
    if problems:
        print("page problems: %s" % problems, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

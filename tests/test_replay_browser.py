"""The HTML replay in a real browser (docs/replay.md): headless Chromium opens the file written by
`aiauv-sim view` from disk with the network off, the test moves the time slider to two
positions and takes a screenshot at each, and checks against the run file (h5py) that

- the links are drawn where the run says they are: pixels of the run's colour around the
  projection (with the page's own camera matrices) of the middle of every link, and none just
  beyond the robot's far end,
- the two frames differ where the robot moved, and the link colour is not everywhere,
- the page logged no error or warning, threw nothing and requested nothing but itself,
- two runs overlaid are drawn in two colours, and a failed run says where and why it ended.

    test_replay_browser.py AIAUV_SIM SOURCE_DIR

Exit 0 passed, 1 failed, 77 skipped (no chromium, or no h5py, numpy or PIL), with the reason.
"""
import colorsys
import io
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

try:
    import h5py
    import numpy as np
    import yaml
    from PIL import Image
except ImportError as e:  # setup.sh installs python3-h5py, -numpy, -pil, -yaml
    print("SKIP: replay browser test needs h5py, numpy, PIL and yaml: %s" % e)
    sys.exit(77)
from headless_chromium import Browser, find_chromium  # noqa: E402

if not find_chromium():
    print("SKIP: replay browser test: no chromium on PATH (bash scripts/setup.sh installs it)")
    sys.exit(77)

WIDTH, HEIGHT = 800, 500
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p.returncode, p.stdout


def link_colour_mask(image, colour_hex):
    """Pixels whose hue is within 12 degrees of the run colour's, saturated and not dark."""
    rgb = np.asarray(image.convert("RGB"), dtype=float) / 255.0
    c = [int(colour_hex[i:i + 2], 16) / 255.0 for i in (1, 3, 5)]
    hue = colorsys.rgb_to_hsv(*c)[0]
    mx, mn = rgb.max(axis=2), rgb.min(axis=2)
    sat = np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    d = np.maximum(mx - mn, 1e-9)
    h = np.where(mx == r, ((g - b) / d) % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4)) / 6
    dh = np.abs(((h - hue) + 0.5) % 1.0 - 0.5)
    return (dh < 12 / 360) & (sat > 0.35) & (mx > 0.15)


def project(probe, points):
    """Pixel coordinates of inertial points through the page's camera (column-major matrices)."""
    view = np.array(probe["view"]).reshape(4, 4).T
    proj = np.array(probe["projection"]).reshape(4, 4).T
    h = np.c_[points, np.ones(len(points))] @ (proj @ view).T
    ndc = h[:, :3] / h[:, 3:4]
    return np.c_[(ndc[:, 0] + 1) / 2 * probe["width"], (1 - ndc[:, 1]) / 2 * probe["height"]]


def rotate(q, v):
    """v rotated by the unit quaternion q = (w, x, y, z)."""
    w, u = q[0], np.asarray(q[1:])
    return v + 2 * np.cross(u, np.cross(u, v) + w * v)


def link_points(run_file, t):
    """The middle of every link's body (origin + R (l/2, 0, 0), l from the robot file kept as
    provenance) and a point 0.25 m beyond the far end of the last link, at time t."""
    with h5py.File(run_file, "r") as f:
        time = f["/time"][:]
        pos = f["/links/position"][:]
        quat = f["/links/quaternion"][:]
        robot = yaml.safe_load(f["/provenance/robot_file"].asstr()[0])
    lengths = [link["length_m"] for link in robot["links"]]
    k = min(int(np.searchsorted(time, t - 1e-9)), len(time) - 1)
    check(abs(time[k] - t) < 1e-9, "slider time %g is not a sample time" % t)
    mids = np.array([pos[k, i] + rotate(quat[k, i], np.array([lengths[i] / 2, 0, 0]))
                     for i in range(len(lengths))])
    beyond = pos[k, -1] + rotate(quat[k, -1], np.array([lengths[-1] + 0.25, 0, 0]))
    return mids, beyond, k


def colour_near(mask, xy, r=3):
    x, y = int(round(xy[0])), int(round(xy[1]))
    if not (0 <= x < mask.shape[1] and 0 <= y < mask.shape[0]):
        return False
    return bool(mask[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1].any())


def set_slider(browser, fraction):
    browser.evaluate("(function(){var s=document.getElementById('slider');"
                     "s.value=String(%d);s.dispatchEvent(new Event('input'));})()"
                     % round(fraction * 100000))
    return json.loads(browser.evaluate("document.getElementById('aiauv-probe').textContent"))


def main():
    sim, source = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="aiauv-replay-browser-")
    smc = os.path.join(work, "smc.h5")
    pid = os.path.join(work, "pid.h5")
    failed = os.path.join(work, "fl.h5")
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig2_smc_fast.yaml"), "-q", "-o", smc])
    if not check(rc == 0, "the SMC run failed: " + out):
        return
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig4_pid_fast.yaml"), "-q", "-o", pid])
    check(rc == 0, "the PID run failed: " + out)
    # Feedback linearisation with allocation fails on the nominal set (docs/paper-reproduction.md).
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig5_fl_alloc_fast.yaml"), "-q", "-o", failed])
    check(rc == 1, "the FL run should fail (exit 1), exit %d: %s" % (rc, out))

    page = os.path.join(work, "smc.html")
    rc, out = run([sim, "view", smc, "-o", page])
    if not check(rc == 0 and os.path.getsize(page) > 0, "view failed: " + out):
        return
    overlay = os.path.join(work, "overlay.html")
    rc, out = run([sim, "view", smc, pid, "-o", overlay, "-q"])
    check(rc == 0, "view of two runs failed: " + out)
    ended = os.path.join(work, "failed.html")
    rc, out = run([sim, "view", failed, "-o", ended, "-q"])
    check(rc == 0, "view of a failed run failed: " + out)

    with Browser(WIDTH, HEIGHT) as browser:
        print("chromium %s, network namespace: %s" % (browser.evaluate("navigator.userAgent"),
                                                    browser.namespaced))
        browser.open("file://" + page + "#probe&size=%dx%d" % (WIDTH, HEIGHT))
        images, probes, mids, outside = [], [], [], []
        for fraction in (0.125, 0.9375):  # t = 20 s (straight) and 150 s (bent) of 160 s
            probe = set_slider(browser, fraction)
            check(probe["ready"] and probe["errors"] == [], "page errors: %s" % probe["errors"])
            image = Image.open(io.BytesIO(browser.screenshot()))
            check(image.size == (WIDTH, HEIGHT), "screenshot size %s" % (image.size,))
            m, beyond, k = link_points(smc, probe["time"])
            check(probe["frames"] == [k], "page frame %s, run sample %d" % (probe["frames"], k))
            images.append(image)
            probes.append(probe)
            mids.append(project(probe, m))
            outside.append(project(probe, beyond[None, :])[0])
            image.save(os.path.join(work, "t%g.png" % probe["time"]))
        colour = probes[0]["colours"][0]
        masks = [link_colour_mask(im, colour) for im in images]
        for i in range(2):
            hits = [colour_near(masks[i], xy) for xy in mids[i]]
            check(all(hits), "t = %g s: no link colour at the projected middle of links %s "
                  "(pixels %s)" % (probes[i]["time"], [j for j, h in enumerate(hits) if not h],
                                   np.round(mids[i]).tolist()))
            check(not colour_near(masks[i], outside[i], r=1),
                  "t = %g s: link colour beyond the end of the robot" % probes[i]["time"])
            share = masks[i].mean()
            check(0.001 < share < 0.2, "link colour covers %.3f of the frame" % share)
        # Where the robot moved by more than a link radius on screen, the old place lost the
        # link colour, and the two frames differ around the robot.
        moved = np.linalg.norm(mids[0] - mids[1], axis=1) > 12
        check(moved.any(), "the robot did not move on screen between the two frames")
        gone = [not colour_near(masks[1], xy, r=1) for xy in mids[0][moved]]
        check(any(gone), "the link colour stayed everywhere the robot left")
        a = np.asarray(images[0].convert("RGB"), dtype=int)
        b = np.asarray(images[1].convert("RGB"), dtype=int)
        lo = np.floor(np.r_[mids[0], mids[1]].min(axis=0)).astype(int)
        hi = np.ceil(np.r_[mids[0], mids[1]].max(axis=0)).astype(int)
        region = np.abs(a - b)[max(lo[1], 0):hi[1] + 1, max(lo[0], 0):hi[0] + 1].sum(axis=2) > 30
        check(region.mean() > 0.02, "the frames hardly differ where the robot moved (%.4f)" % region.mean())
        # Nothing went wrong on the page, and it asked for nothing but itself.
        check(browser.problems() == [], "console problems: %s" % browser.problems())
        others = [u for u in browser.requests() if not u.startswith("file://" + page)]
        check(others == [], "the page requested %s" % others)

        # Two runs overlaid: the second colour appears too.
        browser.open("file://" + overlay + "#probe&size=%dx%d&t=150" % (WIDTH, HEIGHT))
        probe = json.loads(browser.evaluate("document.getElementById('aiauv-probe').textContent"))
        image = Image.open(io.BytesIO(browser.screenshot()))
        check(len(probe["colours"]) == 2, "overlay colours %s" % probe["colours"])
        for c in probe["colours"]:
            check(link_colour_mask(image, c).mean() > 0.001, "overlay: colour %s not drawn" % c)
        check(browser.problems() == [], "overlay console problems: %s" % browser.problems())

        # A failed run ends where it failed, and says so at its end.
        browser.open("file://" + ended + "#probe&size=%dx%d" % (WIDTH, HEIGHT))
        probe = set_slider(browser, 1.0)
        with h5py.File(failed, "r") as f:
            end = float(f["/time"][-1])
            message = f.attrs["status_message"]
        check(abs(probe["t_end"] - end) < 1e-9, "replay ends at %g, the run at %g" % (probe["t_end"], end))
        banner = browser.evaluate("getComputedStyle(document.getElementById('ended')).display + '|' +"
                                  "document.getElementById('ended').textContent")
        check(banner.startswith("block|") and "failed" in banner and message[:30] in banner,
              "no end-of-run banner with the reason: %r" % banner)
        hud = browser.evaluate("document.getElementById('hud').textContent")
        check("failed at t = %.3f s" % end in hud, "the status line does not say where: %r" % hud[:300])
        check(browser.problems() == [], "failed-run console problems: %s" % browser.problems())
    print("screenshots in " + work)


if __name__ == "__main__":
    main()
    if failures:
        print("%d failed" % len(failures))
        sys.exit(1)
    print("replay browser test passed")

"""The HTML replay in a real browser (docs/replay.md): headless Chromium opens the file written by
`aiauv-sim view` from disk with the network off, the test moves the time slider to two
positions and takes a screenshot at each, and checks against the run file (h5py) that

- the links are drawn where the run says they are: pixels of the run's colour around the
  projection (with the page's own camera matrices) of the middle of every link, and none just
  beyond the robot's far end,
- the two frames differ where the robot moved, and the link colour is not everywhere,
- the page logged no error or warning, threw nothing and requested nothing but itself,
- two runs overlaid are drawn in two colours, and a failed run says where and why it ended,
- what the page does to draw a frame cheaply draws the same picture: the water surface (the
  clear colour or screen-space triangles, and the water tint in the materials) against the
  translucent plane itself (page parameter 'plain') from above, from far away, close up and
  from below; the simplified trail stays within its tolerance of every sample and its bright
  part ends at the current one; the text and the slider show the time the playback was paused
  at; a software WebGL draws without antialiasing unless aa=1 asks for it; the text panels are
  opaque layers whose text nodes change only when their text does; a run's links are one draw
  whatever their number, its arrows and task frames a few (and the arrows where the thrusts are,
  gone when switched off); a robot of 13 links drawn in batches of fewer looks the same.

    replay/test_replay_browser.py AIAUV_SIM SOURCE_DIR

Exit 0 passed, 1 failed, 77 skipped (no chromium, or no h5py, numpy or PIL), with the reason.
"""
import colorsys
import io
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))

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


def shot(browser):
    return np.asarray(Image.open(io.BytesIO(browser.screenshot())).convert("RGB"), dtype=int)


def probe_of(browser):
    return json.loads(browser.evaluate("document.getElementById('aiauv-probe').textContent"))


def drag(browser, dx, dy):
    """Drag the view with the left button from the middle of the canvas (orbits the camera)."""
    x, y = WIDTH // 2, HEIGHT // 2
    browser.call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left",
                 buttons=1, clickCount=1)
    for i in range(1, 5):
        browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=x + dx * i // 4,
                     y=y + dy * i // 4, button="left", buttons=1)
    browser.call("Input.dispatchMouseEvent", type="mouseReleased", x=x + dx, y=y + dy,
                 button="left", buttons=0, clickCount=1)


def check_water(browser, page):
    """The page without the plane against the page with it ('plain'), at the same views."""
    covers = []
    for view, dy in (("t=20", 0), ("t=20&zoom=0.15", 0), ("t=150&follow&zoom=3", 0), ("t=20", -140)):
        pictures, probes = [], []
        for extra in ("", "&plain"):
            browser.open("file://%s#probe&size=%dx%d&%s%s" % (page, WIDTH, HEIGHT, view, extra))
            if dy:
                drag(browser, 0, dy)
            pictures.append(shot(browser))
            probes.append(probe_of(browser))
        check(probes[0]["view"] == probes[1]["view"], "%s: the two pages' cameras differ" % view)
        d = np.abs(pictures[0] - pictures[1]).max(axis=2)
        # Pixels where the faint frames are drawn before or after the plane may differ a little.
        check((d > 6).mean() < 0.002, "%s (drag %d): the water surface without the plane differs "
              "from the plane in %.4f of the pixels (max %d)" % (view, dy, (d > 6).mean(), d.max()))
        covers.append(probes[0]["water_cover"])
    # Most of the view (the clear colour is the water's), a part of it (triangles), all of it.
    check(covers[0] > 0.5, "default view: the water covers %.3f of the view" % covers[0])
    check(0 < covers[1] < 0.5, "far view: the water covers %.3f of the view" % covers[1])
    check(covers[2] > 0.999, "close view: the water covers %.3f of the view" % covers[2])
    check(covers[3] > 0, "view from below: the water covers %.3f of the view" % covers[3])


def segment_distances(points, a, b):
    """Distance of every point to the nearest of the segments a[i]-b[i]."""
    best = np.full(len(points), np.inf)
    for i in range(0, len(a), 64):
        u = (b[i:i + 64] - a[i:i + 64])[None]
        d = points[:, None, :] - a[i:i + 64][None]
        f = np.clip((d * u).sum(axis=2) / np.maximum((u * u).sum(axis=2), 1e-300), 0, 1)
        best = np.minimum(best, np.linalg.norm(d - f[..., None] * u, axis=2).min(axis=1))
    return best


def check_trail(browser, run_file):
    """The simplified base link path is within its tolerance of every sample, and its bright
    part ends at the current sample."""
    with h5py.File(run_file, "r") as f:
        base = f["/links/position"][:, 0, :]
    trail = np.array(browser.evaluate(
        "Array.prototype.slice.call(window.aiauvReplay.runs[0].trailAll.geometry"
        ".getAttribute('position').array)")).reshape(-1, 3)
    size = browser.evaluate("window.aiauvReplay.runs[0].links.reduce(function (s, l) {"
                            " return s + Math.max(l.length, 2 * l.radius); }, 0)")
    check(len(trail) < len(base) / 3, "the trail keeps %d of %d samples" % (len(trail), len(base)))
    far = segment_distances(base, trail[:-1], trail[1:]).max()
    check(far < 1e-5 * size + 1e-6, "a sample lies %.3g m from the trail (tolerance %.3g m)"
          % (far, 1e-5 * size))
    for fraction in (0.3, 0.9375):
        probe = set_slider(browser, fraction)
        k = probe["frames"][0]
        done = browser.evaluate(
            "(function () { var g = window.aiauvReplay.runs[0].trailDone.geometry;"
            " var n = g.drawRange.count, a = g.getAttribute('position').array;"
            " return { n: n, line: Array.prototype.slice.call(a, 0, 3 * n) }; })()")
        line = np.array(done["line"]).reshape(-1, 3)
        check(np.abs(line[-1] - base[k]).max() < 1e-6,
              "the bright trail ends at %s, the sample %d at %s" % (line[-1], k, base[k]))
        check(np.abs(line[:-1] - trail[:len(line) - 1]).max() < 1e-9 and len(line) >= 2,
              "the bright trail is not the start of the trail")


def check_paused_text(browser):
    """Played and paused, five times: the clock shows the time it stopped at every time (while
    playing, the text is rewritten at most ten times a second, so a page that did not write it
    at the pause would show an earlier time most times)."""
    for i in range(5):
        start = probe_of(browser)["time"]
        browser.evaluate("document.getElementById('play').click()")
        # A software WebGL on a loaded machine may stall for a second or more before its first
        # frames: wait until the clock moves (at most 20 s), then play a little longer.
        deadline = time.monotonic() + 20.0
        while probe_of(browser)["time"] <= start and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.1 + 0.07 * i)
        browser.evaluate("document.getElementById('play').click()")
        probe = probe_of(browser)
        clock = browser.evaluate("document.getElementById('clock').textContent")
        check(probe["time"] > start, "playing did not advance the time: %g" % probe["time"])
        check(clock.startswith("t = %.2f s" % probe["time"]),
              "paused at %g s, the clock says %r" % (probe["time"], clock))
        value = int(browser.evaluate("document.getElementById('slider').value"))
        want = round((probe["time"] - probe["t_start"]) / (probe["t_end"] - probe["t_start"]) * 100000)
        check(abs(value - want) <= 1, "paused at %g s, the slider is at %d, not %d"
              % (probe["time"], value, want))


def check_text_panels(browser):
    """The panels are opaque, each its own layer (will-change), and playing rewrites only the
    text nodes whose text changed: no element of the text is replaced."""
    styles = browser.evaluate(
        "['hud', 'clock', 'ended', 'legend', 'controls'].map(function (id) {"
        " var s = getComputedStyle(document.getElementById(id));"
        " return [id, s.backgroundColor, s.willChange]; })")
    for name, background, will_change in styles:
        check(background.startswith("rgb("), "#%s: background %s is not opaque" % (name, background))
        check(will_change == "transform", "#%s: will-change %r" % (name, will_change))
    browser.evaluate(
        "(function () { window.textChanges = { nodes: 0, same: 0, text: 0 };"
        " var o = new MutationObserver(function (list) { list.forEach(function (m) {"
        "  if (m.type === 'childList') window.textChanges.nodes++;"
        "  else if (m.oldValue === m.target.nodeValue) window.textChanges.same++;"
        "  else window.textChanges.text++; }); });"
        " ['hud', 'clock'].forEach(function (id) { o.observe(document.getElementById(id),"
        "  { childList: true, subtree: true, characterData: true, characterDataOldValue: true }); });"
        " window.textObserver = o; })()")
    start = probe_of(browser)["time"]
    browser.evaluate("document.getElementById('play').click()")
    deadline = time.monotonic() + 20.0
    while probe_of(browser)["time"] <= start + 0.5 and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)
    browser.evaluate("document.getElementById('play').click()")
    changes = browser.evaluate("window.textObserver.takeRecords(); window.textChanges")
    check(changes["text"] > 0, "playing changed no text: %s" % changes)
    check(changes["nodes"] == 0 and changes["same"] == 0,
          "playing replaced elements of the text or rewrote unchanged text: %s" % changes)


LINKS_ONLY = "hide=water,grid,trail,tasks,arrows"  # a frame of the links' draws alone


def check_few_draws(browser, page, smc):
    """All links of a run are one draw (and one more for the edges of links out of the fluid), a
    run's arrows one line and one mesh object, its task frames two line objects: a frame takes
    a fixed number of draws per run, whatever its number of links; the arrows are drawn (pixels
    of the thrust colour while the thrusts are large), and none with the switch off."""
    with h5py.File(smc, "r") as f:
        links = f["/links/position"].shape[1]
    browser.open("file://%s#probe&size=%dx%d&t=20&%s" % (page, WIDTH, HEIGHT, LINKS_ONLY))
    check(probe_of(browser)["draw_calls"] == 1, "the %d links take %d draws"
          % (links, probe_of(browser)["draw_calls"]))
    browser.open("file://%s#probe&size=%dx%d&t=20" % (page, WIDTH, HEIGHT))
    probe = probe_of(browser)
    # links + arrows (2) + task frames (2) + set-point marker + trail (2) + grid + water
    check(probe["draw_calls"] <= 10, "a frame takes %d draws (%d links)"
          % (probe["draw_calls"], links))
    yellow = link_colour_mask(Image.open(io.BytesIO(browser.screenshot())), "#ffd23a")
    browser.evaluate("document.getElementById('thrust').click()")
    none = link_colour_mask(Image.open(io.BytesIO(browser.screenshot())), "#ffd23a")
    check(yellow.sum() > 30, "t = 20 s: %d pixels of the thrust colour" % yellow.sum())
    check(none.sum() < 0.1 * yellow.sum(), "thrusts off: still %d pixels of the thrust colour "
          "(%d on)" % (none.sum(), yellow.sum()))


def check_link_batches(browser, page, run_file):
    """A robot with more links (the dual-arm space robot: 13, all out of the fluid, so with their
    edges drawn) takes the same two draws for its links; where the uniforms hold fewer links
    than the robot has, the links are drawn in batches (forced with batch=N), each one draw of
    bodies and one of edges, and the picture is the same; the links are where the run says."""
    with h5py.File(run_file, "r") as f:
        links = f["/links/position"].shape[1]
    pictures = []
    for batch, draws in ((0, 2), (4, 2 * -(-links // 4)), (1, 2 * links)):
        view = "t=2.5&hud=0" + ("&batch=%d" % batch if batch else "")
        browser.open("file://%s#probe&size=%dx%d&%s&%s" % (page, WIDTH, HEIGHT, view, LINKS_ONLY))
        got = probe_of(browser)["draw_calls"]
        check(got == draws, "%d links, batch=%d: %d draws, not %d" % (links, batch, got, draws))
        browser.open("file://%s#probe&size=%dx%d&%s" % (page, WIDTH, HEIGHT, view))
        probe = probe_of(browser)
        check(probe["errors"] == [], "batch=%d: page errors %s" % (batch, probe["errors"]))
        pictures.append(shot(browser))
        if batch == 0:
            m, _, k = link_points(run_file, probe["time"])
            mask = link_colour_mask(Image.fromarray(pictures[0].astype(np.uint8)),
                                    probe["colours"][0])
            hits = [colour_near(mask, xy) for xy in project(probe, m)]
            check(all(hits), "space robot: no link colour at the middle of links %s"
                  % [j for j, h in enumerate(hits) if not h])
    for batch, picture in zip((4, 1), pictures[1:]):
        d = np.abs(picture - pictures[0]).max(axis=2)
        check((d > 6).sum() <= 2, "batch=%d: %d pixels differ from one batch (max %d)"
              % (batch, (d > 6).sum(), d.max()))


def main():
    sim, source = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="aiauv-replay-browser-")
    smc = os.path.join(work, "smc.h5")
    pid = os.path.join(work, "pid.h5")
    failed = os.path.join(work, "fl.h5")
    space = os.path.join(work, "space.h5")
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig2_smc_fast.yaml"), "-q", "-o", smc])
    if not check(rc == 0, "the SMC run failed: " + out):
        return
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig4_pid_fast.yaml"), "-q", "-o", pid])
    check(rc == 0, "the PID run failed: " + out)
    # Feedback linearisation with allocation fails on the nominal set (docs/paper-reproduction.md).
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig5_fl_alloc_fast.yaml"), "-q", "-o", failed])
    check(rc == 1, "the FL run should fail (exit 1), exit %d: %s" % (rc, out))
    rc, out = run([sim, "run", os.path.join(source, "scenarios/vms/space_smc.yaml"), "-q",
                   "--set", "duration_s=3", "-o", space])
    check(rc == 0, "the space robot run failed: " + out)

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
    space_page = os.path.join(work, "space.html")
    rc, out = run([sim, "view", space, "-o", space_page, "-q"])
    check(rc == 0, "view of the space robot run failed: " + out)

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

        # Drawing cheaply draws the same picture.
        browser.open("file://" + page + "#probe&size=%dx%d" % (WIDTH, HEIGHT))
        probe = probe_of(browser)
        if probe["software_gl"]:
            check(not probe["antialias"], "a software WebGL draws with antialiasing")
        else:
            check(probe["antialias"], "a GPU draws without antialiasing")
        check_trail(browser, smc)
        set_slider(browser, 0.125)
        check_paused_text(browser)
        check_text_panels(browser)
        check_few_draws(browser, page, smc)
        check_link_batches(browser, space_page, space)
        browser.open("file://" + page + "#probe&aa=1&size=%dx%d" % (WIDTH, HEIGHT))
        check(probe_of(browser)["antialias"], "aa=1: no antialiasing")
        check_water(browser, page)
        check(browser.problems() == [], "console problems: %s" % browser.problems())
    print("screenshots in " + work)


if __name__ == "__main__":
    main()
    if failures:
        print("%d failed" % len(failures))
        sys.exit(1)
    print("replay browser test passed")

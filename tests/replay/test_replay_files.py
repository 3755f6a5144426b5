"""`aiauv-sim view` on run files of every kind (docs/replay.md), checked against the run files:

- the glTF export read back: one node per link, 2 animation samplers per link with one key per
  sample, unit quaternions, translations equal to /links/position to 1e-6, times to /time;
- bad input: a missing file, an HDF5 file that is not a run, a corrupt file (exit 2), an
  unwritable output (exit 4), output = input and an unknown extension (exit 2), each with the
  file in the message and nothing (no temporary either) left at the output path;
- a run of every robot of configs/robots/: the scene has its links with their shapes (hull
  boxes, out-of-fluid links) and its actuators; an open-loop run (no tasks); an interrupted run
  (ends at its last sample and says so); a run without /links/* (poses by forward kinematics,
  equal to the recorded ones); a 200 Hz run decimated to a documented rate with the last sample;
- the videos: a GIF with one frame per video frame time, the run's colour drawn, frames that
  change; an MP4 through ffmpeg (or a clear error without it).

    replay/test_replay_files.py AIAUV_SIM SOURCE_DIR       (exit 0 passed, 1 failed, 77 skipped)
"""
import base64
import glob
import json
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time

try:
    import h5py
    import numpy as np
    from PIL import Image
except ImportError as e:
    print("SKIP: replay file test needs h5py, numpy and PIL: %s" % e)
    sys.exit(77)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def run(cmd, **kw):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    return p.returncode, p.stdout


def scene_of(html_path):
    text = open(html_path, encoding="utf-8").read()
    start = text.index('<script type="application/json" id="aiauv-scene">') + 49
    return json.loads(text[start:text.index("</script>", start)])


def f32(b64):
    return np.frombuffer(base64.b64decode(b64), dtype="<f4")


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    check(magic == 0x46546C67 and version == 2 and length == len(data), "bad glb header")
    json_len, json_type = struct.unpack_from("<II", data, 12)
    check(json_type == 0x4E4F534A, "first chunk is not JSON")
    gltf = json.loads(data[20:20 + json_len])
    bin_len, bin_type = struct.unpack_from("<II", data, 20 + json_len)
    check(bin_type == 0x004E4942, "second chunk is not BIN")
    binary = data[28 + json_len:28 + json_len + bin_len]

    def accessor(i):
        a = gltf["accessors"][i]
        v = gltf["bufferViews"][a["bufferView"]]
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
        dtype = {5126: "<f4", 5125: "<u4"}[a["componentType"]]
        arr = np.frombuffer(binary, dtype=dtype, count=a["count"] * width,
                            offset=v.get("byteOffset", 0) + a.get("byteOffset", 0))
        return arr.reshape(a["count"], width) if width > 1 else arr
    return gltf, accessor


def test_glb(sim, work, source):
    h5 = os.path.join(work, "smc.h5")
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig2_smc_fast.yaml"), "-q",
                   "-o", h5])
    check(rc == 0, "SMC run: " + out)
    glb = os.path.join(work, "smc.glb")
    rc, out = run([sim, "view", h5, "-o", glb])
    if not check(rc == 0, "glb export: " + out):
        return
    with h5py.File(h5, "r") as f:
        t = f["/time"][:]
        pos = f["/links/position"][:]
        names = list(f["/model/link_names"].asstr()[:])
    gltf, accessor = read_glb(glb)
    check(len(gltf["nodes"]) == len(names), "nodes %d, links %d" % (len(gltf["nodes"]), len(names)))
    check([n["name"] for n in gltf["nodes"]] == names, "node names are not the link names")
    anim = gltf["animations"][0]
    check(len(anim["samplers"]) == 2 * len(names), "samplers %d" % len(anim["samplers"]))
    for s in anim["samplers"]:
        check(gltf["accessors"][s["input"]]["count"] == len(t), "a sampler's keys are not the samples")
    times = accessor(anim["samplers"][0]["input"])
    check(np.all(np.diff(times) > 0), "key times not increasing")
    check(np.max(np.abs(times - t)) <= 1e-5 * max(1, t[-1]), "key times differ from /time")
    worst_p, worst_q = 0.0, 0.0
    for ch in anim["channels"]:
        node, path = ch["target"]["node"], ch["target"]["path"]
        values = accessor(anim["samplers"][ch["sampler"]]["output"])
        if path == "translation":
            worst_p = max(worst_p, float(np.max(np.abs(values - pos[:, node, :]))))
        else:
            worst_q = max(worst_q, float(np.max(np.abs(np.linalg.norm(values, axis=1) - 1))))
    check(worst_p <= 1e-6, "translations differ from /links/position by %g" % worst_p)
    check(worst_q <= 1e-6, "rotations are not unit quaternions (%g)" % worst_q)
    for m in gltf["meshes"]:
        check(len(m["primitives"][0]["attributes"]) >= 2, "mesh without positions and normals")
    print("glb: %d nodes, %d keys, |p - /links/position| <= %.2g m" % (len(names), len(t), worst_p))


def expect_error(sim, args, code, text, output, label):
    rc, out = run([sim, "view"] + args)
    check(rc == code, "%s: exit %d, expected %d: %s" % (label, rc, code, out))
    check(text in out, "%s: message lacks %r: %s" % (label, text, out))
    if output:
        left = glob.glob(output + "*") + glob.glob(os.path.splitext(output)[0] + ".tmp-*")
        check(left == [], "%s: left %s" % (label, left))


def test_bad_input(sim, work):
    good = os.path.join(work, "smc.h5")
    out = os.path.join(work, "bad", "out.html")
    os.makedirs(os.path.dirname(out))
    missing = os.path.join(work, "missing.h5")
    expect_error(sim, [missing, "-o", out], 2, missing, out, "missing file")
    notrun = os.path.join(work, "notrun.h5")
    with h5py.File(notrun, "w") as f:
        f["x"] = [1.0, 2.0]
    expect_error(sim, [notrun, "-o", out], 2, "not a run file", out, "not a run file")
    corrupt = os.path.join(work, "corrupt.h5")
    data = open(good, "rb").read()
    open(corrupt, "wb").write(data[:len(data) // 3])  # a truncated copy
    expect_error(sim, [corrupt, "-o", out], 2, corrupt, out, "corrupt file")
    garbage = os.path.join(work, "garbage.h5")
    open(garbage, "wb").write(b"\x89HDF\r\n\x1a\n" + os.urandom(4096))
    expect_error(sim, [garbage, "-o", out], 2, garbage, out, "garbage file")
    nodir = os.path.join(work, "no", "such", "dir", "out.html")
    expect_error(sim, [good, "-o", nodir], 4, "does not exist", nodir, "missing output directory")
    expect_error(sim, [good, "-o", os.path.join(work, "bad")], 2, "unknown output kind", None,
                 "directory as output")
    dir_html = os.path.join(work, "adir.html")
    os.makedirs(dir_html)
    expect_error(sim, [good, "-o", dir_html], 4, "not a regular file", None, "directory named .html")
    expect_error(sim, [good, "-o", good], 2, "refusing to overwrite", None, "output = input")
    check(open(good, "rb").read() == data, "output = input changed the run file")
    expect_error(sim, [good, "-o", os.path.join(work, "x.png")], 2, "unknown output kind",
                 os.path.join(work, "x.png"), "unknown extension")
    expect_error(sim, [good, good, "-o", os.path.join(work, "two.glb")], 2, "one run",
                 os.path.join(work, "two.glb"), "two runs in a glb")
    # A good file beside a bad one writes nothing either.
    expect_error(sim, [good, missing, "-o", out], 2, missing, out, "one bad file of two")


def test_robots(sim, work, source):
    """One short run per robot of configs/robots/, through a scenario that uses it."""
    cases = {"eelume_table1": "scenarios/paper/fig2_smc_fast.yaml",
             "eelume_table3": "scenarios/paper/fig7_smc_table3_fast.yaml",
             "bluerov2_heavy_arm6": "scenarios/vms/uvms_smc.yaml",
             "dual_arm_space_robot": "scenarios/vms/space_smc.yaml",
             "hexarotor_arm3": "scenarios/vms/aerial_smc.yaml"}
    robots = sorted(os.path.basename(p)[:-5] for p in glob.glob(os.path.join(source, "configs/robots/*.yaml")))
    check(sorted(cases) == robots, "robots %s, cases for %s" % (robots, sorted(cases)))
    for robot, scenario in sorted(cases.items()):
        h5 = os.path.join(work, robot + ".h5")
        rc, out = run([sim, "run", os.path.join(source, scenario), "-q", "--set", "duration_s=3",
                       "-o", h5])
        if not check(rc == 0, "%s run: %s" % (robot, out)):
            continue
        html = os.path.join(work, robot + ".html")
        rc, out = run([sim, "view", h5, "-o", html, "-q"])
        if not check(rc == 0, "%s view: %s" % (robot, out)):
            continue
        scene = scene_of(html)["runs"][0]
        with h5py.File(h5, "r") as f:
            names = list(f["/model/link_names"].asstr()[:])
            thrusters = list(f["/model/thruster_names"].asstr()[:]) if "/model/thruster_names" in f else []
            pos = f["/links/position"][:]
        check([l["name"] for l in scene["links"]] == names, "%s: links differ" % robot)
        check([a["name"] for a in scene["actuators"]] == thrusters, "%s: actuators differ" % robot)
        check(scene["frames"] == len(pos), "%s: %d frames of %d samples" % (robot, scene["frames"], len(pos)))
        p = f32(scene["position"]).reshape(pos.shape)
        check(np.max(np.abs(p - pos)) < 1e-5, "%s: positions differ" % robot)
        shapes = [l["shape"] for l in scene["links"]]
        check("sphere" not in shapes, "%s: links drawn as markers: %s" % (robot, scene["notes"]))
        if robot == "bluerov2_heavy_arm6":
            check(shapes[0] == "box", "the BlueROV hull is not a box")
        if robot in ("hexarotor_arm3", "dual_arm_space_robot"):
            check(not any(l["in_fluid"] for l in scene["links"]), "%s: links drawn in the fluid" % robot)
            check(not scene["liquid"] or robot == "hexarotor_arm3" and False, "%s: water drawn" % robot)
        else:
            check(scene["liquid"], "%s: no water" % robot)
        check(scene["tasks"], "%s: no tasks" % robot)


def test_open_loop_and_kinematics(sim, work, source):
    scenario = os.path.join(source, "scenarios/examples/open_loop_surge.yaml")
    with_links = os.path.join(work, "surge.h5")
    without = os.path.join(work, "surge_nolinks.h5")
    rc, out = run([sim, "run", scenario, "-q", "--set", "duration_s=5", "-o", with_links])
    check(rc == 0, "open-loop run: " + out)
    rc, out = run([sim, "run", scenario, "-q", "--set", "duration_s=5", "--set", "output.links=false",
                   "-o", without])
    check(rc == 0, "open-loop run without links: " + out)
    scenes = []
    for h5 in (with_links, without):
        html = h5[:-3] + ".html"
        rc, out = run([sim, "view", h5, "-o", html])
        if not check(rc == 0, "view %s: %s" % (h5, out)):
            return
        scenes.append(scene_of(html)["runs"][0])
    check(scenes[0]["tasks"] == [] and scenes[0]["controller"] == "open_loop" or scenes[0]["tasks"] == [],
          "open-loop run shows tasks")
    check(any("forward kinematics" in n or "computed from" in n for n in scenes[1]["notes"]),
          "no note that poses were computed: %s" % scenes[1]["notes"])
    a, b = f32(scenes[0]["position"]), f32(scenes[1]["position"])
    check(a.shape == b.shape and np.max(np.abs(a - b)) < 1e-5,
          "forward-kinematics poses differ from /links/position by %g" % np.max(np.abs(a - b)))
    qa, qb = f32(scenes[0]["quaternion"]).reshape(-1, 4), f32(scenes[1]["quaternion"]).reshape(-1, 4)
    dots = np.abs(np.sum(qa * qb, axis=1))  # q and -q are the same rotation
    check(np.min(dots) > 1 - 1e-5, "forward-kinematics orientations differ")


def test_interrupted(sim, work, source):
    h5 = os.path.join(work, "interrupted.h5")
    # The GSTA reference scenario (RK4 at 1e-4 s) runs long enough to be interrupted.
    p = subprocess.Popen([sim, "run", os.path.join(source, "scenarios/paper/fig3_gsta.yaml"), "-q",
                          "-o", h5], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while not glob.glob(h5 + ".tmp-*") and time.time() < deadline and p.poll() is None:
        time.sleep(0.05)
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    rc = p.wait(timeout=120)
    if not check(rc == 130, "interrupted run exit %d" % rc):
        return
    html = os.path.join(work, "interrupted.html")
    rc, out = run([sim, "view", h5, "-o", html])
    check(rc == 0 and "interrupted at t = " in out, "view of an interrupted run: " + out)
    scene = scene_of(html)["runs"][0]
    with h5py.File(h5, "r") as f:
        t = f["/time"][:]
    check(scene["status"] == "interrupted" and "SIGINT" in scene["message"],
          "status %r, message %r" % (scene["status"], scene["message"]))
    check(scene["end_time"] == float(t[-1]) and scene["frames"] == len(t),
          "replay ends at %g with %d frames, the run at %g with %d" % (scene["end_time"], scene["frames"], t[-1], len(t)))


def test_decimation(sim, work, source):
    h5 = os.path.join(work, "fast_rate.h5")
    rc, out = run([sim, "run", os.path.join(source, "scenarios/paper/fig2_smc_fast.yaml"), "-q",
                   "--set", "duration_s=10.01", "--set", "output.rate_hz=200", "-o", h5])
    check(rc == 0, "200 Hz run: " + out)
    html = os.path.join(work, "fast_rate.html")
    rc, out = run([sim, "view", h5, "-o", html])
    check(rc == 0 and "every 7th" in out, "decimation not reported: " + out)
    scene = scene_of(html)["runs"][0]
    with h5py.File(h5, "r") as f:
        t = f["/time"][:]
        pos = f["/links/position"][:]
    keep = list(range(0, len(t), 7))
    if keep[-1] != len(t) - 1:
        keep.append(len(t) - 1)
    times = np.frombuffer(base64.b64decode(scene["time"]), dtype="<f8")
    check(scene["stride"] == 7 and scene["recorded_samples"] == len(t), "stride %s" % scene["stride"])
    check(np.array_equal(times, t[keep]), "kept times are not every 7th sample and the last")
    p = f32(scene["position"]).reshape(-1, pos.shape[1], 3)
    check(np.max(np.abs(p - pos[keep])) < 1e-5, "decimated positions are not the samples'")
    check(any("decimated" in n for n in scene["notes"]), "the page does not say it is decimated")
    # --max-rate 0 keeps every sample.
    rc, out = run([sim, "view", h5, "-o", html, "--max-rate", "0", "-q"])
    check(rc == 0 and scene_of(html)["runs"][0]["frames"] == len(t), "--max-rate 0 dropped samples")


def test_video(sim, work):
    h5 = os.path.join(work, "smc.h5")
    gif = os.path.join(work, "smc.gif")
    rc, out = run([sim, "view", h5, "-o", gif, "--width", "200", "--height", "120", "--fps", "5",
                   "--speed", "20", "-q"])
    if not check(rc == 0, "gif: " + out):
        return
    im = Image.open(gif)
    check(im.n_frames == 41, "gif frames %d, expected 160 s / (20 s/s / 5 fps) + 1 = 41" % im.n_frames)
    frames = []
    for i in (0, im.n_frames - 1):
        im.seek(i)
        frames.append(np.asarray(im.convert("RGB"), dtype=int))
    check(im.size == (200, 120), "gif size %s" % (im.size,))
    orange = [(np.abs(f - [232, 120, 42]).sum(axis=2) < 90).mean() for f in frames]
    check(all(o > 0.002 for o in orange), "the run's colour is not drawn in the gif: %s" % orange)
    check(np.abs(frames[0] - frames[1]).sum(axis=2).astype(bool).mean() > 0.005, "gif frames do not change")
    mp4 = os.path.join(work, "smc.mp4")
    rc, out = run([sim, "view", h5, "-o", mp4, "--width", "321", "--height", "180", "--fps", "10",
                   "--speed", "40", "-q"])
    ffprobe = subprocess.run(["sh", "-c", "command -v ffmpeg"], stdout=subprocess.PIPE).returncode == 0
    if ffprobe:
        check(rc == 0, "mp4: " + out)
        p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=nb_read_frames,width,height", "-of", "json", mp4],
                           stdout=subprocess.PIPE, text=True)
        info = json.loads(p.stdout)["streams"][0]
        check(int(info["nb_read_frames"]) == 41 and info["width"] == 320 and info["height"] == 180,
              "mp4 stream %s" % info)
    else:
        check(rc == 4 and "ffmpeg not found" in out and not os.path.exists(mp4), "mp4 without ffmpeg: " + out)
    check(glob.glob(os.path.join(work, "*.tmp-*")) == [], "temporary files left")


def main():
    sim, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    work = tempfile.mkdtemp(prefix="aiauv-replay-files-")
    test_glb(sim, work, source)
    test_bad_input(sim, work)
    test_robots(sim, work, source)
    test_open_loop_and_kinematics(sim, work, source)
    test_interrupted(sim, work, source)
    test_decimation(sim, work, source)
    test_video(sim, work)
    print("files in " + work)


if __name__ == "__main__":
    main()
    if failures:
        print("%d failed" % len(failures))
        sys.exit(1)
    print("replay file test passed")

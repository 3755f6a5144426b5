#!/usr/bin/env python3
"""scripts/plot_run.py's angle unwrapping, thrust axis and title, on synthetic data.

- unwrap() and continuous_angles(): a yaw that turns through +-pi several times comes out as
  the straight line it is, its set-point and reference on the value's branch; a series that
  starts on the other side of +-pi is moved by a whole turn onto the reference's branch.
- Run() on a small synthetic run file (written with h5py, read as plot_run.py reads it, with
  aiauv.read_run): the orientation panel is continuous, the joint task
  (joint angles are not wrapped) keeps its set-point step of more than pi.
- plot_actuator_panel(): the axis follows the thrusts; a limit far above them is named off
  scale and not drawn, a limit near them is drawn.
- build_title(): a long status message is shown whole.

    AIAUV_SIM=build/aiauv-sim /usr/bin/python3 tests/test_plot_run_angles.py WORKDIR
                                                              (exit 0 pass, 1 fail)
"""
import importlib.util
import math
import sys
from pathlib import Path

import h5py
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))  # plot_run.py imports find_aiauv from there
spec = importlib.util.spec_from_file_location("plot_run", ROOT / "scripts" / "plot_run.py")
plot_run = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot_run)
plt = plot_run.plt

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}")


def wrap(x):
    return (np.asarray(x) + math.pi) % (2.0 * math.pi) - math.pi


t = np.linspace(0.0, 20.0, 401)  # 20 Hz
yaw = 0.1 + 0.8 * t  # 16 rad: through +-pi two and a half times

# unwrap(): the wrapped series back to the line; NaN samples stay NaN and do not break it.
check(np.allclose(plot_run.unwrap(wrap(yaw)), yaw, atol=1e-12), "unwrap of a turning yaw")
holes = wrap(yaw)
holes[[5, 200]] = np.nan
out = plot_run.unwrap(holes)
check(np.isnan(out[5]) and np.isnan(out[200]), "unwrap keeps NaN samples")
check(np.allclose(np.delete(out, [5, 200]), np.delete(yaw, [5, 200]), atol=1e-12),
      "unwrap across NaN samples")

# continuous_angles(): value wrapped, the reference continuous (the filter's state), the
# set-point a constant; all three curves on one branch.
series = plot_run.Series(wrap(yaw)[:, None].copy(), reference=yaw[:, None].copy(),
                         setpoint=np.full((t.size, 1), 0.1))
plot_run.continuous_angles(series, [0])
check(np.allclose(series.value[:, 0], yaw, atol=1e-12), "the value is unwrapped")
check(np.max(np.abs(np.diff(series.value[:, 0]))) < 0.1, "no jump of 2 pi left in the value")
check(np.allclose(series.reference[:, 0], yaw), "the continuous reference is unchanged")
check(np.allclose(series.setpoint[:, 0], 0.1), "a constant set-point is unchanged")

# A roll that hovers at +-pi (the robot upside down) against a reference that starts at +pi:
# the value is drawn near +180 deg, not as a bar between +-180 deg.
roll = math.pi - 0.02 + 0.05 * np.sin(3.0 * t)
series = plot_run.Series(wrap(roll)[:, None].copy(), reference=np.full((t.size, 1), math.pi))
check(np.ptp(series.value[:, 0]) > 6.0, "the synthetic roll does wrap")
plot_run.continuous_angles(series, [0])
check(np.allclose(series.value[:, 0], roll, atol=1e-12),
      "a roll at +-pi is moved onto the reference's branch")

# Run(): a synthetic run file with an orientation task, a joint task and thrusters.
work = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")
path = work / "angles.h5"
joint_sp = np.where(t < 10.0, 0.0, 3.5)  # a joint step of 3.5 rad: not a wrap
joint_value = 3.5 * (1.0 - np.exp(-np.maximum(t - 10.0, 0.0)))
thrust = np.column_stack([9.0 * np.sin(0.3 * t), -6.0 * np.cos(0.2 * t)])
with h5py.File(path, "w") as f:
    f.attrs["status"] = "failed"
    f.attrs["end_time_s"] = 20.0
    message = ("CVODE stalled: its last 1000 steps covered 0.000979 s up to t = 96.5073 s "
               "(mean step 9.79e-07 s, below integrator.min_mean_step_s = 1e-06 s); the state "
               "is diverging")
    f.attrs["status_message"] = message
    f.attrs["controller"] = "feedback_linearisation"
    f.attrs["actuation"] = "allocation"
    f["/time"] = t
    g = f.create_group("/tasks/heading")
    g.attrs["type"] = "link_orientation"
    g.attrs["component_names"] = ["yaw"]
    g.attrs["units"] = ["rad"]
    g.attrs["stack_index"] = 0
    g["value"] = wrap(yaw)[:, None]
    g["reference"] = yaw[:, None]
    g["setpoint"] = np.full((t.size, 1), 16.1)
    g = f.create_group("/tasks/bend")
    g.attrs["type"] = "joint_configuration"
    g.attrs["component_names"] = ["joint1"]
    g.attrs["units"] = ["rad"]
    g.attrs["stack_index"] = 1
    g["value"] = joint_value[:, None]
    g["setpoint"] = joint_sp[:, None]
    d = f.create_dataset("/actuators/thrust", data=thrust)
    d.attrs["units"] = "N"
    f["/model/thrust_limits"] = np.array([100.0, 100.0])
    f["/actuators/joint_torque"] = np.zeros((t.size, 1))
f = plot_run.aiauv.read_run(path)
run = plot_run.Run(path, "angles", f, None, None)
title, abnormal = plot_run.build_title(path, f)
panels = {spec.key[1]: s for spec, s, _ in run.panels}
check(np.allclose(panels["heading"].value[:, 0], yaw, atol=1e-12),
      "Run(): the orientation task's value is unwrapped")
check(np.allclose(panels["bend"].setpoint[:, 0], joint_sp),
      "Run(): a joint set-point step of 3.5 rad is kept (joint angles are not wrapped)")
check(message.split(";")[0] in title, f"the title holds the whole status clause: {title}")
check(abnormal, "a failed run's title is marked")

# The thrust panel: peak 9 N against a 100 N limit: scaled to the data, the limit named.
fig, ax = plt.subplots()
drawn = plot_run.plot_actuator_panel(ax, [(run, run.thrust, run.thruster_names, "k")],
                                     "Thruster forces", "force", "N", limits=run.limits)
low, high = ax.get_ylim()
check(not drawn, "a limit 11 times the peak is not drawn")
check(9.0 < high < 15.0 and -15.0 < low < -9.0, f"thrust axis scaled to the data: {low}, {high}")
notes = [x.get_text() for x in ax.texts]
check(any("±100 N limit off scale" in x for x in notes), f"the off-scale limit is named: {notes}")
plt.close(fig)
# Peak 80 N: the limit is near and drawn, the axis holds it.
fig, ax = plt.subplots()
drawn = plot_run.plot_actuator_panel(ax, [(run, run.thrust * 80.0 / 9.0, run.thruster_names,
                                           "k")], "Thruster forces", "force", "N",
                                     limits=run.limits)
check(drawn, "a limit near the peak is drawn")
check(ax.get_ylim()[1] > 100.0, "the axis holds a drawn limit")
check(any("±100 N limit" in h.get_label() for h in ax.get_legend_handles_labels()[0]),
      "the drawn limit is in the legend")
plt.close(fig)

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("PASS")

#!/usr/bin/env python3
"""Plot aiauv-sim runs: one panel per task and unit, then the thrusts and the joint torques.

Each task of the run's stack gets one panel per unit of its components (a link_pose task: its
positions in m, its angles in deg), titled with the task's name, link and component names, in
the order of the controller's stack. For the paper's stack this is the layout of its Figures
2-9, six panels in a 3 x 2 grid:

    (a) centre_pose x, y, z               (b) centre_pose roll, pitch, yaw
    (c) front_orientation pitch, yaw      (d) back_orientation pitch, yaw
    (e) thruster forces                   (f) joint torques

A task panel shows the task value /tasks/<name>/value (solid) against the filtered reference
/tasks/<name>/reference (dashed) and the raw set-point /tasks/<name>/setpoint (thin dotted),
one colour per component (x/roll blue, y/pitch orange, z/yaw green). What a task is comes from
the attributes of /tasks/<name> (type, component_names, units, stack_index, link;
docs/output.md); files written before those attributes existed fall back to the task YAML kept
as provenance. A run without tasks (open loop) shows the base position and orientation and the
base's linear and angular velocity instead. The thrust panel of an ideal-actuation run (nothing
allocated, /actuators/thrust is zero) draws /actuators/thrust_required, the thrusts the
commanded force would need. Angles are stored in rad and drawn in degrees; orientation angles
(every radian component of a task but a joint_configuration, and the base's Euler angles) are
unwrapped, so that a run that rolls over draws a continuous curve instead of a bar between
+-180 deg (continuous_angles; the stored error stays wrapped, as the controller sees it).

The thrust panel is scaled to the data. A limit (/model/thrust_limits) within or near the data
(at most LIMIT_NEAR = 1.5 times the peak) is drawn dashed at +-limit and named in the legend; a
limit far above the data is named "off scale" in the panel's corner. --thrust-scale limits
scales the axis to hold the limits instead.

Several runs are overlaid in one figure: each run one colour, each component one line style;
the value of every run and the set-point of the first. The legend names the runs by their file
names, or by --label (one per run, in order).

Usage:
    /usr/bin/python3 scripts/plot_run.py RUN.h5 [RUN2.h5 ...] [-o FIG.png] [--label NAME ...]
                                         [--tmin S] [--tmax S] [--dpi N]
                                         [--thrust-scale data|limits]
    /usr/bin/python3 scripts/plot_run.py --each RUN.h5 [RUN2.h5 ...]   # RUN.png beside each

--each draws one figure per run instead of overlaying them, each next to its run file, in one
process (matplotlib is imported once: scripts/reproduce_paper.sh uses it); an unusable run file
is reported and skipped, and the exit code is then 2.

Reads the run files through the Python package aiauv (aiauv.read_run, docs/python.md; found
by scripts/find_aiauv.py) and needs numpy and matplotlib (Agg backend, no display), and PyYAML
for old files without task attributes. On the development machine the Debian interpreter
/usr/bin/python3 has them (python3-numpy, python3-matplotlib, python3-yaml); the pyenv `python3` first in PATH does not, so run the script with
/usr/bin/python3 explicitly there.

Exit codes: 0 figure written; 1 the figure could not be written; 2 bad arguments, the package
aiauv not found, or a run file is missing, unreadable, not HDF5, not a run of aiauv-sim (no
/time or no status attribute) or has no usable /time.
"""

import argparse
import math
import os
import sys
import textwrap
from pathlib import Path

# Reading a file that aiauv-sim still has open for writing (its *.tmp-<pid> file) needs this.
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
except ImportError as exc:  # pragma: no cover - depends on the interpreter
    sys.stderr.write(
        f"plot_run.py: {exc}\n"
        "plot_run.py needs numpy and matplotlib; on this machine run it with "
        "/usr/bin/python3\n")
    sys.exit(2)

from find_aiauv import aiauv  # noqa: E402  (exit code 2 and how to build it when missing)


# One colour per component axis, shared by all panels: x / roll / u / p blue, and so on.
AXIS_COLOURS = ("tab:blue", "tab:orange", "tab:green")
AXIS_NAMES = (("x", "y", "z"), ("roll", "pitch", "yaw"), ("u", "v", "w"), ("p", "q", "r"))
# Overlays: one line style per component (the colour is the run's).
COMPONENT_DASHES = ("-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)),
                    (0, (8, 2)), (0, (3, 1, 1, 1)))

ACTUAL_STYLE = dict(linestyle="-", linewidth=1.6)
REFERENCE_STYLE = dict(linestyle="--", linewidth=1.4)
SETPOINT_STYLE = dict(linestyle=":", linewidth=0.9, alpha=0.8)
# The plant's true task value, recorded when the controller uses another model (value_plant).
TRUE_STYLE = dict(linestyle="-.", linewidth=1.2, alpha=0.9)
# Overlays: every run's value, the first run's set-point.
OVERLAY_VALUE_WIDTH = 1.4
OVERLAY_SETPOINT_STYLE = dict(color="0.35", linewidth=0.9, alpha=0.8)
# The y-axis label of a panel by the unit of its components, as stored.
QUANTITIES = {"m": "position", "rad": "angle", "m/s": "velocity", "rad/s": "angular rate"}


class RunFileError(Exception):
    """A run file cannot be used at all (exit code 2)."""


# --------------------------------------------------------------------------- reading


def as_str_list(value):
    """A string-array attribute as a list of str (a scalar string: one element)."""
    return [str(v) for v in value] if isinstance(value, (list, tuple)) else [str(value)]


def root_attr(run, name):
    """A root attribute of an aiauv.Run as str, or None."""
    return aiauv.attr(run.attrs, name)


def read_array(run, key, task=None):
    """The dataset `key` of the layout (aiauv.layout; of `task`) of an aiauv.Run as a float
    array, or None when it is absent or not numeric."""
    dataset = run.get(aiauv.layout.path(key, task))
    if dataset is None or dataset.data.dtype == object:  # absent, or a string dataset
        return None
    return np.asarray(dataset.data, dtype=float)


def read_names(run, key, count, fallback):
    """The string dataset `key` as a list of str, padded / cut to count, numbered fallback
    names."""
    dataset = run.get(aiauv.layout.path(key))
    names = [str(v) for v in dataset.data.reshape(-1)] if dataset is not None else []
    names = names[:count]
    names += [f"{fallback}{i + 1}" for i in range(len(names), count)]
    return names


class Window:
    """The selected samples: a boolean mask over /time."""

    def __init__(self, time, tmin, tmax):
        self.mask = np.isfinite(time)
        if tmin is not None:
            self.mask &= time >= tmin
        if tmax is not None:
            self.mask &= time <= tmax
        self.time = time[self.mask]

    def cut(self, data):
        """Rows of data in the window, or None when data does not have one row per sample."""
        if data is None or data.ndim == 0 or data.shape[0] != self.mask.shape[0]:
            return None
        data = data[self.mask]
        return data.reshape(data.shape[0], -1)


# ------------------------------------------------- task descriptions of files without attributes
# Files written before /tasks/<name> carried type, component_names and units: the task YAML kept
# as provenance, found by pattern (no YAML parser needed).

LEGACY_COMPONENTS = {
    "link_pose": (("x", "m"), ("y", "m"), ("z", "m"),
                  ("roll", "rad"), ("pitch", "rad"), ("yaw", "rad")),
    "link_position": (("x", "m"), ("y", "m"), ("z", "m")),
    "link_orientation": (("roll", "rad"), ("pitch", "rad"), ("yaw", "rad")),
}
LEGACY_DEFAULT_TYPES = {"centre_pose": "link_pose", "front_orientation": "link_orientation",
                        "back_orientation": "link_orientation"}


def task_sources(run):
    """The parsed texts that may hold the task definitions: the kinematic-control file and the
    scenario (aiauv.Run.provenance_yaml); a text that is missing or not YAML is left out."""
    import yaml  # only old files need it
    trees = []
    for name in ("kinematic_control_file", "scenario"):
        try:
            tree = run.provenance_yaml(name)
        except (yaml.YAMLError, TypeError):
            continue
        if tree is not None:
            trees.append(tree)
    return trees


def named_mappings(tree):
    """Every mapping with a `name` key in a parsed YAML tree, in document order."""
    if isinstance(tree, dict):
        if "name" in tree:
            yield tree
        children = tree.values()
    elif isinstance(tree, list):
        children = tree
    else:
        return
    for child in children:
        yield from named_mappings(child)


def task_from_yaml(trees, task):
    """(type, component indices, position) of the task named `task` in parsed YAML texts: the
    first mapping named so, its position the number of named mappings before it (the order of
    the stack as written); None for what is not found."""
    types = tuple(LEGACY_COMPONENTS) + ("joint_configuration",)
    position = 0
    for tree in trees:
        for entry in named_mappings(tree):
            if str(entry["name"]) != task:
                position += 1
                continue
            task_type = entry.get("type") if entry.get("type") in types else None
            indices = None
            comps = entry.get("components")
            if isinstance(comps, list):
                names = [n for n, _ in LEGACY_COMPONENTS.get(task_type or "", ())]
                indices = []
                for item in comps:
                    item = str(item).strip()
                    if item.isdigit():
                        indices.append(int(item))
                    elif item in names:
                        indices.append(names.index(item))
                    elif item:
                        indices = None
                        break
            return task_type, indices, position
    return None, None, None


def legacy_description(run, name, width, trees):
    """(type, component names, units, order, guessed) of a task from an old file."""
    raw = read_array(run, "task_components", name)
    indices = [int(round(c)) for c in raw.reshape(-1)] if raw is not None else None
    task_type, text_indices, position = task_from_yaml(trees, name)
    if indices is None or len(indices) != width:
        indices = text_indices
    guessed = False
    if indices is None or len(indices) != width:
        indices = list(range(width))  # all components, in order: the default selection
        guessed = raw is None and text_indices is None and width < 6
    if task_type is None:
        task_type = LEGACY_DEFAULT_TYPES.get(name, "link_pose" if width == 6 else None)
    if task_type == "joint_configuration":
        joints = read_names(run, "joint_names", max(indices, default=-1) + 1, "joint")
        components = [(joints[i], "rad") for i in indices]
    elif task_type in LEGACY_COMPONENTS and all(0 <= i < len(LEGACY_COMPONENTS[task_type])
                                                for i in indices):
        components = [LEGACY_COMPONENTS[task_type][i] for i in indices]
    else:
        components = [(f"component {i}", "") for i in indices]
    names = [c[0] for c in components]
    units = [c[1] for c in components]
    order = position if position is not None else math.inf
    return task_type, names, units, order, guessed


# --------------------------------------------------------------------------- the run's data


class Series:
    """Columns of a run to draw in one panel: the value and, for tasks, the commanded series."""

    def __init__(self, value, reference=None, setpoint=None, value_plant=None):
        self.value = value
        self.reference = reference
        self.setpoint = setpoint
        self.value_plant = value_plant


class PanelSpec:
    """One panel: a key shared by the runs that draw into it, a title, the component names and
    the unit (as stored) of its columns."""

    def __init__(self, key, title, names, unit):
        self.key = key
        self.title = title
        self.names = names
        self.unit = unit


def display_unit(unit):
    """Angles are drawn in degrees: (unit shown, scale from the stored unit)."""
    if unit == "rad":
        return "deg", math.degrees(1.0)
    if unit == "rad/s":
        return "deg/s", math.degrees(1.0)
    return unit, 1.0


def unwrap(column):
    """An angle series [rad] made continuous: np.unwrap over its finite samples (a jump of more
    than pi between two samples is taken as a wrap at +-pi, not as motion)."""
    out = np.array(column, dtype=float)
    finite = np.isfinite(out)
    if finite.sum() > 1:
        out[finite] = np.unwrap(out[finite])
    return out


def first_finite(column):
    finite = np.flatnonzero(np.isfinite(column))
    return column[finite[0]] if finite.size else None


def continuous_angles(series, columns):
    """Orientation angles of a Series drawn without the jumps of +-pi wrapping, in place.

    The task value and value_plant are Euler angles of a rotation, stored in [-pi, pi]: a run
    that rolls over would draw a solid bar between +-180 deg. Each of value, value_plant,
    reference and set-point is unwrapped (the reference filter and the task error take the short
    way across +-pi, so an unwrapped set-point step is the step the controller follows), then
    moved by whole turns onto the branch of the reference (else the set-point, else the value)
    at its first sample, so that the curves of one component start together. The stored error
    (/tasks/<name>/error) stays wrapped: it is the error the controller acts on."""
    names = ("reference", "setpoint", "value", "value_plant")
    for c in columns:
        present = [n for n in names
                   if getattr(series, n) is not None and c < getattr(series, n).shape[1]]
        for n in present:
            getattr(series, n)[:, c] = unwrap(getattr(series, n)[:, c])
        anchor = next((first_finite(getattr(series, n)[:, c]) for n in present
                       if first_finite(getattr(series, n)[:, c]) is not None), None)
        if anchor is None:
            continue
        for n in present:
            start = first_finite(getattr(series, n)[:, c])
            if start is not None:
                turns = round((anchor - start) / (2.0 * math.pi))
                getattr(series, n)[:, c] += 2.0 * math.pi * turns


def is_orientation(task_type, unit):
    """Whether a task component is an orientation angle (wrapped): a radian component of any
    task but joint_configuration (joint angles are not wrapped), as aiauv-sim summary reads it."""
    return unit == "rad" and task_type != "joint_configuration"


class Run:
    """One run file read for plotting (f: its aiauv.Run): its task panels (or the base's), its
    actuators."""

    def __init__(self, path, label, f, tmin, tmax):
        self.path = path
        self.label = label
        time_raw = read_array(f, "time")
        if time_raw is None or time_raw.ndim != 1 or time_raw.size == 0:
            raise RunFileError("no usable /time dataset (is this an aiauv-sim run file?)")
        window = Window(time_raw, tmin, tmax)
        if window.time.size == 0:
            raise RunFileError(
                f"no samples in the time window (the run spans {np.nanmin(time_raw):g} to "
                f"{np.nanmax(time_raw):g} s)")
        self.time = window.time
        self.title, self.abnormal = build_title(path, f)
        self.controller = root_attr(f, "controller")
        self.status = root_attr(f, "status")
        self.ideal = root_attr(f, "actuation") == "ideal"
        self.panels = []  # (PanelSpec, Series, guessed) in drawing order
        self.has_tasks = self.read_tasks(f, window)
        if not self.has_tasks:
            self.read_base(f, window)
        self.read_actuators(f, window)

    def read_tasks(self, f, window):
        trees = None
        tasks = []
        # The task groups by name (as HDF5 lists them); sorted by stack_index below.
        prefix = aiauv.layout.TASKS_GROUP + "/"
        for name in sorted(p[len(prefix):] for p in f.groups
                           if p.startswith(prefix) and "/" not in p[len(prefix):]):
            g = f.groups[aiauv.layout.group_path(aiauv.layout.TASK_GROUP, name)]
            data = {s: window.cut(read_array(f, "task_" + s, name))
                    for s in ("value", "reference", "setpoint", "value_plant")}
            width = next((d.shape[1] for d in data.values() if d is not None), 0)
            if width == 0:
                continue
            names = aiauv.attr(g, "component_names", as_str_list)
            units = aiauv.attr(g, "units", as_str_list)
            task_type = aiauv.attr(g, "type")
            order = aiauv.attr(g, "stack_index", lambda v: float(np.asarray(v).reshape(-1)[0]))
            guessed = False
            if names is None or units is None or len(names) != width or len(units) != width:
                if trees is None:
                    trees = task_sources(f)
                task_type, names, units, legacy_order, guessed = legacy_description(
                    f, name, width, trees)
                order = legacy_order if order is None else order
            tasks.append((math.inf if order is None else order, name, task_type,
                          aiauv.attr(g, "link"), names, units, data, guessed))
        tasks.sort(key=lambda t: (t[0], t[1]))
        for _, name, task_type, link, names, units, data, guessed in tasks:
            # One panel per unit of the task's components, in the order the units first appear.
            for unit in dict.fromkeys(units):
                cols = [c for c, u in enumerate(units) if u == unit]
                shown = ", ".join(names[c] for c in cols)
                where = f" ({link})" if link else ""
                title = f"{name}{where}: {shown}"
                take = lambda d: None if d is None else d[:, cols]  # noqa: E731
                series = Series(take(data["value"]), take(data["reference"]),
                                take(data["setpoint"]), take(data["value_plant"]))
                if is_orientation(task_type, unit):
                    continuous_angles(series, range(len(cols)))
                spec = PanelSpec(("task", name, unit), title, [names[c] for c in cols], unit)
                self.panels.append((spec, series, guessed))
        return bool(tasks)

    def read_base(self, f, window):
        """Open-loop runs: the base's trajectory and velocities."""
        position = window.cut(read_array(f, "base_position"))
        euler = window.cut(read_array(f, "base_euler"))
        velocity = window.cut(read_array(f, "velocity"))
        for key, title, names, unit, data in (
                ("base_position", "base position", AXIS_NAMES[0], "m", position),
                ("base_orientation", "base orientation", AXIS_NAMES[1], "rad", euler),
                ("base_linear_velocity", "base linear velocity (body frame)", AXIS_NAMES[2],
                 "m/s", None if velocity is None else velocity[:, 0:3]),
                ("base_angular_velocity", "base angular velocity (body frame)", AXIS_NAMES[3],
                 "rad/s", None if velocity is None else velocity[:, 3:6])):
            if data is not None and data.shape[1] != len(names):
                data = None
            series = Series(data)
            if key == "base_orientation" and data is not None:
                continuous_angles(series, range(data.shape[1]))
            self.panels.append((PanelSpec((key,), title, list(names), unit), series, False))

    def read_actuators(self, f, window):
        required = window.cut(read_array(f, "thrust_required"))
        thrust = window.cut(read_array(f, "thrust"))
        # Ideal actuation allocates nothing: the thrusts the commanded force would need instead.
        self.thrust_is_required = self.ideal and required is not None
        self.thrust = required if self.thrust_is_required else thrust
        self.thrust_source = aiauv.layout.path("thrust_required" if self.thrust_is_required
                                               else "thrust")
        k = self.thrust.shape[1] if self.thrust is not None else 0
        self.thruster_names = read_names(f, "thruster_names", k, "thruster")
        self.limits = read_array(f, "thrust_limits")
        # Thrusters and rotors give newtons, torque sources (reaction wheels) newton metres: the
        # dataset's units say which ("N", "N m", or "N, N m" for a mix).
        self.thrust_units = (aiauv.attr(f[self.thrust_source].attrs, "units") or "N") if k else "N"
        self.torque = window.cut(read_array(f, "joint_torque"))
        n = self.torque.shape[1] if self.torque is not None else 0
        self.joint_names = read_names(f, "joint_names", n, "joint")


# --------------------------------------------------------------------------- drawing


def note(ax, text):
    """A panel without data: its message in the middle."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center",
            fontsize=11, color="0.35", style="italic", wrap=True)
    ax.set_yticks([])


def component_colour(name, index):
    """x / roll / u / p blue, y / pitch / v / q orange, z / yaw / w / r green; others cycle."""
    for axes in AXIS_NAMES:
        if name in axes:
            return AXIS_COLOURS[axes.index(name)]
    return plt.get_cmap("tab10")(index % 10)


def run_colours(count):
    cmap = plt.get_cmap("tab10" if count <= 10 else "tab20")
    return [cmap(i % cmap.N) for i in range(count)]


def style_legend_handles(with_limits, with_truth=False, with_reference=True):
    """The key to the line styles of the task panels and the limit lines of the thrusts."""
    handles = []
    if with_reference:
        handles.append(Line2D([], [], color="0.2", label="actual (task value)", **ACTUAL_STYLE))
        if with_truth:
            handles[0] = Line2D([], [], color="0.2", label="actual, controller's model",
                                **ACTUAL_STYLE)
            handles.append(Line2D([], [], color="0.2", label="actual, true (plant model)",
                                  **TRUE_STYLE))
        handles += [
            Line2D([], [], color="0.2", label="commanded: filtered reference",
                   **REFERENCE_STYLE),
            Line2D([], [], color="0.2", label="commanded: raw set-point", **SETPOINT_STYLE),
        ]
    if with_limits:
        handles.append(Line2D([], [], color="crimson", linestyle="--", linewidth=1.1,
                              label="thrust limits"))
    return handles


def widen_flat_axis(ax, half_span):
    """A constant trace gets +-half_span around it instead of matplotlib's +-0.05."""
    low, high = ax.dataLim.intervaly
    if np.isfinite(low) and np.isfinite(high) and high - low < 1e-9 * max(1.0, abs(high)):
        centre = 0.5 * (low + high)
        ax.set_ylim(centre - half_span, centre + half_span)


def plot_panel(ax, spec, entries, overlay):
    """One task or base panel. entries: (run, Series or None, guessed, colour) per run."""
    unit, scale = display_unit(spec.unit)
    # A joint task of a 12-joint robot names every joint: wrap it within the panel's width.
    ax.set_title(textwrap.fill(f"{spec.title} [{unit}]" if unit else spec.title, width=75),
                 fontsize=12 if len(spec.title) <= 75 else 9.5)
    what = QUANTITIES.get(spec.unit, "")
    ax.set_ylabel(f"{what} [{unit}]".strip() if unit else what)
    drawn = [(run, s, guessed, colour) for run, s, guessed, colour in entries
             if s is not None and any(x is not None for x in
                                      (s.value, s.reference, s.setpoint))]
    if not drawn:
        what = "task" if spec.key[0] == "task" else "dataset"
        note(ax, f"{what} '{spec.key[1] if spec.key[0] == 'task' else spec.title}' "
                 "not in this run")
        return
    component_handles = []
    remarks = []
    for index, name in enumerate(spec.names):
        if overlay:
            dash = COMPONENT_DASHES[index % len(COMPONENT_DASHES)]
            component_handles.append(Line2D([], [], color="0.2", linestyle=dash,
                                            linewidth=1.6, label=name))
        else:
            colour = component_colour(name, index)
            component_handles.append(Line2D([], [], color=colour, linewidth=2.5, label=name))
    for number, (run, s, guessed, colour) in enumerate(drawn):
        for index, name in enumerate(spec.names):
            if overlay:
                dash = COMPONENT_DASHES[index % len(COMPONENT_DASHES)]
                if number == 0 and s.setpoint is not None and index < s.setpoint.shape[1]:
                    ax.plot(run.time, scale * s.setpoint[:, index], linestyle=dash,
                            **OVERLAY_SETPOINT_STYLE)
                if s.value is not None and index < s.value.shape[1]:
                    ax.plot(run.time, scale * s.value[:, index], color=colour, linestyle=dash,
                            linewidth=OVERLAY_VALUE_WIDTH)
                continue
            c = component_colour(name, index)
            for series, style in ((s.setpoint, SETPOINT_STYLE), (s.reference, REFERENCE_STYLE),
                                  (s.value, ACTUAL_STYLE), (s.value_plant, TRUE_STYLE)):
                if series is not None and index < series.shape[1]:
                    ax.plot(run.time, scale * series[:, index], color=c, **style)
        if spec.key[0] == "task" and not overlay:
            missing = [n for n, x in (("value", s.value), ("reference", s.reference),
                                      ("set-point", s.setpoint)) if x is None]
            if missing:
                remarks.append("not in this run: " + ", ".join(missing))
        if guessed:
            remarks.append("components not recorded: labels assume the first ones")
    if remarks:
        ax.text(0.01, 0.02, "; ".join(dict.fromkeys(remarks)), transform=ax.transAxes,
                fontsize=8, color="0.4", style="italic")
    # The line styles (actual / reference / set-point) are explained once, under the title.
    # Long joint names: fewer, smaller columns. The panels' places are fixed (place_panels), so
    # a legend must fit its own panel: about 75 characters of 8.5 pt labels in one row.
    many = len(component_handles) > 6 or \
        sum(len(h.get_label()) + 4 for h in component_handles) > 75
    ax.legend(handles=component_handles, loc="best", fontsize=6.5 if many else 8.5,
              ncol=min(4, len(component_handles)) if many else len(component_handles),
              framealpha=0.85,
              handlelength=2.4 if overlay else 1.6, columnspacing=1.2)
    widen_flat_axis(ax, 1.0 if unit in ("deg", "deg/s") else 0.1)


# A limit is drawn when it is within or near the data: at most LIMIT_NEAR times the peak.
LIMIT_NEAR = 1.5
# Room above the data for the panel's legend, as a factor of the axis' span.
HEADROOM = 1.3


def plot_actuator_panel(ax, entries, title, what, unit, limits=None, scale_to_limits=False,
                        missing_what="", overlay=False):
    """entries: (run, data N x k or None, channel names, colour) per run. The axis is scaled to
    the data, with the +-limits dashed where they are within or near it and named in a note
    where they are off scale (scale_to_limits: the axis holds every limit). Returns whether a
    limit line was drawn."""
    ax.set_title(f"{title} [{unit}]")
    ax.set_ylabel(f"{what} [{unit}]")
    present = [(run, data, names, colour) for run, data, names, colour in entries
               if data is not None]
    if not present:
        note(ax, f"{missing_what} not in this run")
        return False
    if all(data.shape[1] == 0 for _, data, _, _ in present):
        note(ax, f"no {missing_what.split('/')[-1].replace('_', ' ')} channels in this robot")
        return False
    peak, low, high = 0.0, 0.0, 0.0
    for run, data, names, colour in present:
        if overlay:
            for column in range(data.shape[1]):
                ax.plot(run.time, data[:, column], color=colour, linewidth=0.9, alpha=0.8)
        else:
            for column, (name, c) in enumerate(zip(names, run_colours(data.shape[1]))):
                ax.plot(run.time, data[:, column], color=c, linewidth=1.2, label=name)
        finite = data[np.isfinite(data)]
        if finite.size:
            peak = max(peak, float(np.max(np.abs(finite))))
            low, high = min(low, float(finite.min())), max(high, float(finite.max()))
    levels = np.array([])
    if limits is not None and limits.size:
        levels = np.unique(np.abs(limits[np.isfinite(limits) & (limits > 0)]))
    near = [float(x) for x in levels if scale_to_limits or x <= LIMIT_NEAR * peak]
    far = [float(x) for x in levels if float(x) not in near]
    for level in near:
        ax.axhline(level, color="crimson", linestyle="--", linewidth=1.1,
                   label=f"±{level:g} {unit} limit")
        ax.axhline(-level, color="crimson", linestyle="--", linewidth=1.1)
    if far:  # top left, in the room kept above the data; the legend goes top right
        shown = ", ".join(f"±{x:g}" for x in far)
        ax.text(0.01, 0.97, f"{shown} {unit} limit{'s' if len(far) > 1 else ''} off scale",
                transform=ax.transAxes, ha="left", va="top", fontsize=8.5, color="crimson",
                bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.5))
    if levels.size == 0:  # nothing to compare with (joint torques): matplotlib's scale
        widen_flat_axis(ax, 1.0)
    elif peak > 0 or near:
        # From zero to the data on each side, and to a drawn limit on a side the data reach
        # (the whole +-limit when the axis is to hold the limits); room above for the legend.
        top = max(near, default=0.0)
        if scale_to_limits:
            low, high = min(low, -top), max(high, top)
        elif top > 0:
            low = -top if low < 0 else low
            high = top if high > 0 else high
        span = high - low
        ax.set_ylim(low - 0.08 * span, high + (HEADROOM - 1.0) * span)
    else:
        ax.set_ylim(-1.0, 1.0)
    if peak == 0.0:
        ax.text(0.5, 0.3, "all zero in this run", transform=ax.transAxes, ha="center",
                fontsize=10, color="0.35", style="italic")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper right" if levels.size else "best", fontsize=7.5, ncol=4,
                  framealpha=0.85, handlelength=1.5, columnspacing=1.0)
    return bool(near)


# --------------------------------------------------------------------------- the figure


# The longest status message a title shows (about two lines of the figure's width).
MESSAGE_CHARS = 240
# The figure title's line width in characters and the height of one of its lines [in].
TITLE_CHARS = 140
TITLE_LINE_IN = 0.22


def build_title(run_path, f):
    parts = [Path(run_path).stem]
    name = root_attr(f, "run_name") or root_attr(f, "scenario_name")
    if name and name != parts[0]:
        parts.append(f"scenario {name}")
    controller = root_attr(f, "controller")
    if controller:
        parts.append(f"controller {controller}")
    status = root_attr(f, "status")
    if status:
        text = f"status {status}"
        end = f.attrs.get("end_time_s")
        if status != "completed":
            message = root_attr(f, "status_message")
            if end is not None:
                try:
                    text += f" at t = {float(end):g} s"
                except (TypeError, ValueError):
                    pass
            if message:
                # Solver messages can be long (CVODE repeats its warnings): the first clause,
                # whole (the title wraps); only a clause beyond three lines is shortened.
                message = message.split(";")[0].strip()
                if len(message) > MESSAGE_CHARS:
                    message = message[:MESSAGE_CHARS - 3].rsplit(" ", 1)[0] + " ..."
                text += f" ({message})"
        parts.append(text)
    return "  |  ".join(parts), (status not in (None, "completed"))


def panel_layout(runs):
    """The panels of the figure: the union of the runs' panels in order of first appearance.
    Runs with tasks decide; the base panels only when no run has tasks."""
    with_tasks = [r for r in runs if r.has_tasks]
    specs = {}
    for run in (with_tasks or runs):
        for spec, _, _ in run.panels:
            specs.setdefault(spec.key, spec)
    return list(specs.values())


def make_figure(runs, args):
    overlay = len(runs) > 1
    colours = run_colours(len(runs))
    specs = panel_layout(runs)
    count = len(specs) + 2
    ncols = 2
    nrows = max(1, math.ceil(count / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(14, 10 * nrows / 3), sharex=True,
                             squeeze=False)
    flat = list(axes.flat)
    letters = "abcdefghijklmnopqrstuvwxyz"

    def lettered(i, text):
        return f"({letters[i]}) {text}" if i < len(letters) else text

    for i, spec in enumerate(specs):
        entries = []
        for run, colour in zip(runs, colours):
            found = next(((s, g) for p, s, g in run.panels if p.key == spec.key), (None, False))
            entries.append((run, found[0], found[1], colour))
        shown = PanelSpec(spec.key, lettered(i, spec.title), spec.names, spec.unit)
        plot_panel(flat[i], shown, entries, overlay)

    any_required = any(r.thrust_is_required for r in runs)
    all_required = all(r.thrust_is_required for r in runs)
    units = runs[0].thrust_units
    forces = "Thruster forces" if units == "N" else "Actuator torques" if units == "N m" \
        else "Actuator inputs"
    what = {"N": "force", "N m": "torque"}.get(units, "input")
    thrust_title = ("Thrusts required (ideal actuation: f = T⁺ τ_b)" if all_required
                    else f"{forces} (ideal runs: required)" if any_required
                    else forces)
    limits = next((r.limits for r in runs if r.limits is not None), None)
    with_limits = plot_actuator_panel(
        flat[len(specs)], [(r, r.thrust, r.thruster_names, c) for r, c in zip(runs, colours)],
        lettered(len(specs), thrust_title), what, units, limits=limits,
        scale_to_limits=args.thrust_scale == "limits", missing_what=runs[0].thrust_source,
        overlay=overlay)
    plot_actuator_panel(flat[len(specs) + 1],
                        [(r, r.torque, r.joint_names, c) for r, c in zip(runs, colours)],
                        lettered(len(specs) + 1, "Joint torques"), "torque", "N m",
                        missing_what=aiauv.layout.path("joint_torque"), overlay=overlay)
    for ax in flat[count:]:
        ax.set_visible(False)

    t0 = min(r.time[0] for r in runs)
    t1 = max(r.time[-1] for r in runs)
    for ax in flat[:count]:
        ax.grid(True, linewidth=0.5, alpha=0.5)
        ax.set_xlim(t0, t1 if t1 > t0 else t0 + 1.0)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    if count % ncols:  # the last row is not full: the panel above the empty slot gets a label
        flat[count - ncols].set_xlabel("time [s]")
        flat[count - ncols].xaxis.set_tick_params(labelbottom=True)

    if overlay:
        title = "overlay:  " + "  |  ".join(
            f"{r.label} ({', '.join(x for x in (r.controller, r.status) if x)})" for r in runs)
        abnormal = any(r.abnormal for r in runs)
    else:
        title, abnormal = runs[0].title, runs[0].abnormal
    # A long status message must not run off the page: the title wraps, and the legend and
    # the panels move down by its extra lines.
    title = textwrap.fill(title, width=TITLE_CHARS, break_on_hyphens=False)
    fig.suptitle(title, fontsize=13 if not overlay else 11,
                 color="crimson" if abnormal else "black", y=0.995)
    height_in = fig.get_size_inches()[1]
    any_task = any(r.has_tasks for r in runs)
    if overlay:
        handles = [Line2D([], [], color=c, linewidth=2.5, label=r.label)
                   for r, c in zip(runs, colours)]
        if any_task:
            handles.append(Line2D([], [], label=f"set-point ({runs[0].label})",
                                  **OVERLAY_SETPOINT_STYLE))
        handles += style_legend_handles(with_limits, with_reference=False)
    else:
        with_truth = any(s.value_plant is not None for _, s, _ in runs[0].panels)
        handles = style_legend_handles(with_limits, with_truth, with_reference=any_task)
    if handles:
        legend_top_in = 0.13 + TITLE_LINE_IN * (title.count("\n") + 1)
        fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 8),
                   fontsize=9.5, frameon=False,
                   bbox_to_anchor=(0.5, 1 - legend_top_in / height_in), handlelength=2.8)
    title_lines = [max(flat[r * ncols + c].get_title().count("\n") + 1
                       for c in range(ncols) if r * ncols + c < count) for r in range(nrows)]
    legend_rows = math.ceil(len(handles) / 8) if handles else 0
    place_panels(fig, nrows, ncols,
                 header_in=(0.72 + TITLE_LINE_IN * title.count("\n")
                            + 0.22 * max(0, legend_rows - 1)),
                 title_lines=title_lines)
    return fig


def place_panels(fig, nrows, ncols, header_in, title_lines):
    """Margins and gaps in inches, from the layout's known text: the figure title and legend
    take header_in at the top, a panel title one line each (title_lines per row), y tick
    labels and label about 0.8 in on the left of each column. This replaces tight_layout,
    which measured every text twice and cost a third of each figure's time (the paper study
    draws ten); tick labels are at most about seven characters (matplotlib's offset text takes
    the rest), which the fixed widths hold."""
    width_in, height_in = fig.get_size_inches()
    left_in, right_in, gap_x_in = 0.80, 0.15, 0.90
    line_in = 0.26  # one line of a 12 pt panel title with its pad
    top_in = header_in + line_in * title_lines[0] + 0.06
    bottom_in = 0.50
    gaps_y_in = [0.12 + line_in * lines for lines in title_lines[1:]]
    axes_w = (width_in - left_in - right_in - gap_x_in * (ncols - 1)) / ncols
    axes_h = (height_in - top_in - bottom_in - sum(gaps_y_in)) / nrows
    fig.subplots_adjust(left=left_in / width_in, right=1 - right_in / width_in,
                        bottom=bottom_in / height_in, top=1 - top_in / height_in,
                        wspace=gap_x_in / axes_w,
                        hspace=max(gaps_y_in, default=0.0) / axes_h)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="plot_run.py",
        description="Plot aiauv-sim run files (HDF5, docs/output.md): one panel per task and "
                    "unit (the paper's six panels for its stack; the base's trajectory and "
                    "velocities for open-loop runs), the thrusts and the joint torques. Several "
                    "runs are overlaid. Needs the package aiauv, numpy and matplotlib: on this "
                    "machine run it with /usr/bin/python3.",
        epilog="Exit codes: 0 written, 1 could not write the figure, 2 bad arguments or an "
               "unusable run file.")
    parser.add_argument("runs", metavar="RUN.h5", nargs="+",
                        help="run files written by aiauv-sim run; several are overlaid")
    parser.add_argument("-o", "--output", metavar="FIG.png",
                        help="figure to write (default for one run: RUN.png next to the run "
                             "file; required for several); the extension picks the format "
                             "(png, pdf, svg, ...)")
    parser.add_argument("--label", action="append", metavar="NAME",
                        help="legend name of a run, once per run in order (default: the file "
                             "names)")
    parser.add_argument("--tmin", type=float, metavar="S", help="start of the time window [s]")
    parser.add_argument("--tmax", type=float, metavar="S", help="end of the time window [s]")
    parser.add_argument("--dpi", type=float, default=120.0, help="resolution (default 120)")
    parser.add_argument("--thrust-scale", choices=("data", "limits"), default="data",
                        help="the thrust panel's axis: scaled to the thrusts, with the ±limits "
                             "dashed where they are within or near them and named off scale "
                             "otherwise (data, the default), or holding the ±limits (limits)")
    parser.add_argument("--fit-thrust", dest="thrust_scale", action="store_const",
                        const="data", help="the same as --thrust-scale data")
    parser.add_argument("--each", action="store_true",
                        help="one figure per run, RUN.png next to each, instead of an overlay")
    args = parser.parse_args(argv)
    if args.each and (args.output or args.label):
        parser.error("--each writes RUN.png next to each run: it takes neither -o nor --label")
    if args.tmin is not None and args.tmax is not None and args.tmin >= args.tmax:
        parser.error("--tmin must be smaller than --tmax")
    if args.dpi <= 0:
        parser.error("--dpi must be positive")
    if args.label is not None and len(args.label) != len(args.runs):
        parser.error(f"--label given {len(args.label)} times for {len(args.runs)} runs "
                     "(one per run, in order)")
    if len(args.runs) > 1 and not args.output and not args.each:
        parser.error("several runs are overlaid into one figure: name it with -o")
    return args


def read_run(path, label, args):
    """A Run, or (exit code, message) when the file is unusable."""
    if not path.exists():
        return 2, f"{path}: no such file"
    if not path.is_file():
        return 2, f"{path}: not a regular file"
    try:
        f = aiauv.read_run(path)
    except aiauv.NotHdf5Error as exc:
        return 2, f"{path}: cannot read as HDF5: {exc.reason}"
    except aiauv.RunFileError as exc:  # not a run, or a truncated or corrupt file
        return 2, f"{path}: cannot read: {exc.reason}"
    try:
        return Run(path, label, f, args.tmin, args.tmax)
    except RunFileError as exc:
        return 2, f"{path}: {exc}"


def write_figure(runs, output, args):
    """0 when the figure of runs is written to output, else 1 (reported)."""
    fig = make_figure(runs, args)
    try:
        fig.savefig(output, dpi=args.dpi)
    except (OSError, ValueError) as exc:
        sys.stderr.write(f"plot_run.py: cannot write {output}: {exc}\n")
        return 1
    finally:
        plt.close(fig)
    print(output)
    return 0


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    paths = [Path(r) for r in args.runs]
    if args.each:
        status = 0
        for path in paths:
            run = read_run(path, path.stem, args)
            if isinstance(run, tuple):
                sys.stderr.write(f"plot_run.py: {run[1]}\n")
                status = max(status, run[0])
                continue
            status = max(status, write_figure([run], path.with_suffix(".png"), args))
        return status
    labels = args.label or [p.stem for p in paths]
    output = Path(args.output) if args.output else paths[0].with_suffix(".png")
    runs = []
    for path, label in zip(paths, labels):
        run = read_run(path, label, args)
        if isinstance(run, tuple):
            sys.stderr.write(f"plot_run.py: {run[1]}\n")
            return run[0]
        runs.append(run)
    return write_figure(runs, output, args)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Plot one aiauv-sim run the way the paper's Figures 2-9 do: six panels in a 3 x 2 grid.

    (a) centre link position x, y, z      (b) centre link roll, pitch, yaw
    (c) front end pitch and yaw           (d) back end pitch and yaw
    (e) thruster forces, with +-limits    (f) joint torques

Panels (a)-(d) show the task values /tasks/<name>/value (solid) against the filtered
reference /tasks/<name>/reference (dashed) and the raw set-point /tasks/<name>/setpoint (thin
dotted), one colour per component (x/roll blue, y/pitch orange, z/yaw green in every panel).
The tasks are centre_pose (a, b), front_orientation (c) and back_orientation (d); the
components come from /tasks/<name>/components (link_pose: 0-2 position, 3-5 roll/pitch/yaw;
link_orientation and link_position: 0-2). Angles are stored in rad and drawn in degrees.
Panels (e) and (f) are /actuators/thrust and /actuators/joint_torque, named from /model/. A task
or dataset that is missing from the run leaves its panel with a "not in this run" note.
The file layout is docs/output.md.

Usage:
    /usr/bin/python3 scripts/plot_run.py RUN.h5 [-o FIG.png] [--tmin S] [--tmax S] [--dpi N]
                                         [--fit-thrust]

Needs only h5py, numpy and matplotlib (Agg backend, no display). On the development machine
the Debian interpreter /usr/bin/python3 has them (python3-h5py, python3-numpy,
python3-matplotlib); the pyenv `python3` first in PATH does not, so run the script with
/usr/bin/python3 explicitly there.

Exit codes: 0 figure written; 1 the figure could not be written; 2 bad arguments, or the run
file is missing, unreadable, not HDF5 or has no usable /time.
"""

import argparse
import os
import re
import sys
import textwrap
from pathlib import Path

# Reading a file that aiauv-sim still has open for writing (its *.tmp-<pid> file) needs this.
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

try:
    import numpy as np
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
except ImportError as exc:  # pragma: no cover - depends on the interpreter
    sys.stderr.write(
        f"plot_run.py: {exc}\n"
        "plot_run.py needs h5py, numpy and matplotlib; on this machine run it with "
        "/usr/bin/python3\n")
    sys.exit(2)


# One colour per component axis, shared by all task panels: x / roll, y / pitch, z / yaw.
AXIS_COLOURS = ("tab:blue", "tab:orange", "tab:green")
POSITION_NAMES = ("x", "y", "z")
ANGLE_NAMES = ("roll", "pitch", "yaw")

ACTUAL_STYLE = dict(linestyle="-", linewidth=1.6)
REFERENCE_STYLE = dict(linestyle="--", linewidth=1.4)
SETPOINT_STYLE = dict(linestyle=":", linewidth=0.9, alpha=0.8)
# The plant's true task value, recorded when the controller uses another model (value_plant).
TRUE_STYLE = dict(linestyle="-.", linewidth=1.2, alpha=0.9)


class RunFileError(Exception):
    """The run file cannot be used at all (exit code 2)."""


# --------------------------------------------------------------------------- reading helpers


def as_str(value):
    """An attribute or string-dataset element as str (h5py gives bytes or str)."""
    if isinstance(value, np.ndarray):
        if value.size == 0:
            return ""
        value = value.reshape(-1)[0]
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8", errors="replace")
    return str(value)


def root_attr(f, name):
    """A root attribute as str, or None when absent or unreadable."""
    try:
        if name not in f.attrs:
            return None
        return as_str(f.attrs[name])
    except Exception:  # an attribute of an unexpected type: leave it out of the title
        return None


def read_array(f, path):
    """A dataset as a float array, or None when it is absent or not numeric."""
    obj = f.get(path)
    if not isinstance(obj, h5py.Dataset):
        return None
    try:
        data = obj[()]
        return np.asarray(data, dtype=float)
    except (TypeError, ValueError, OSError):
        return None


def read_names(f, path, count, fallback):
    """String dataset as a list of str, padded / cut to count, numbered fallback names."""
    names = []
    obj = f.get(path)
    if isinstance(obj, h5py.Dataset):
        try:
            names = [as_str(v) for v in np.asarray(obj[()]).reshape(-1)]
        except Exception:
            names = []
    names = names[:count]
    names += [f"{fallback}{i + 1}" for i in range(len(names), count)]
    return names


def text_sources(f):
    """Texts that may hold the task definitions: the kinematic-control file and the scenario."""
    texts = []
    for path in ("/provenance/kinematic_control_file",):
        obj = f.get(path)
        if isinstance(obj, h5py.Dataset):
            try:
                texts += [as_str(v) for v in np.asarray(obj[()]).reshape(-1)]
            except Exception:
                pass
    scenario = root_attr(f, "scenario")
    if scenario:
        texts.append(scenario)
    return texts


TASK_TYPES = ("link_pose", "link_position", "link_orientation", "joint_configuration")
COMPONENT_NAMES = {
    "link_pose": ("x", "y", "z", "roll", "pitch", "yaw"),
    "link_position": ("x", "y", "z"),
    "link_orientation": ("roll", "pitch", "yaw"),
}


def task_from_text(texts, task):
    """(type, component indices) of the task named `task` as written in a YAML text, found by
    pattern (no YAML parser needed); None for what is not found."""
    name_re = re.compile(r"name:\s*['\"]?" + re.escape(task) + r"['\"]?\s*(?:[,}\n#]|$)")
    type_re = re.compile(r"\btype:\s*['\"]?(" + "|".join(TASK_TYPES) + r")\b")
    comp_re = re.compile(r"\bcomponents:\s*\[([^\]]*)\]")
    for text in texts:
        for match in name_re.finditer(text):
            # The task's entry: from the list dash before `name` to the next `name:` (the next
            # task), so that `type` and `components` may come before or after `name`.
            start = text.rfind("- ", 0, match.start())
            start = max(start, text.rfind("name:", 0, match.start()) + 1, 0)
            following = re.search(r"\bname:", text[match.end():])
            end = match.end() + following.start() if following else len(text)
            entry = text[start:end]
            found = type_re.search(entry)
            task_type = found.group(1) if found else None
            indices = None
            comps = comp_re.search(entry)
            if comps:
                names = COMPONENT_NAMES.get(task_type or "", ())
                indices = []
                for item in comps.group(1).split(","):
                    item = item.strip().strip("'\"")
                    if re.fullmatch(r"\d+", item):
                        indices.append(int(item))
                    elif item in names:
                        indices.append(names.index(item))
                    elif item:
                        indices = None
                        break
            return task_type, indices
    return None, None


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


class Task:
    """The recorded series of one task; components are (kind, axis, column) with kind
    "position", "angle" or "joint" and column the column in value / reference / set-point."""

    def of_kind(self, kind):
        return [c for c in self.components if c[0] == kind and 0 <= c[1] < 3]


def load_task(f, name, default_type, texts, window):
    task = Task()
    task.name = name
    task.type = None
    task.components = []
    task.present = isinstance(f.get(f"/tasks/{name}"), h5py.Group)
    task.value = task.reference = task.setpoint = task.value_plant = None
    task.guessed = False
    if not task.present:
        return task
    for series in ("value", "reference", "setpoint", "value_plant"):
        setattr(task, series, window.cut(read_array(f, f"/tasks/{name}/{series}")))
    width = next((s.shape[1] for s in (task.value, task.reference, task.setpoint)
                  if s is not None), 0)
    raw = read_array(f, f"/tasks/{name}/components")
    indices = [int(round(c)) for c in raw.reshape(-1)] if raw is not None else None
    task_type, text_indices = task_from_text(texts, name)
    if indices is None or len(indices) != width:
        indices = text_indices
    if indices is None or len(indices) != width:
        indices = list(range(width))   # all components, in order: the default selection
        task.guessed = raw is None and text_indices is None and width < 6
    if task_type is None:
        task_type = "link_pose" if any(i > 2 for i in indices) else default_type
    task.type = task_type
    for column, index in enumerate(indices):
        if task_type == "link_pose":
            kind, axis = ("position" if index < 3 else "angle"), index % 3
        elif task_type == "link_position":
            kind, axis = "position", index
        elif task_type == "link_orientation":
            kind, axis = "angle", index
        else:
            kind, axis = "joint", index
        task.components.append((kind, axis, column))
    return task


# --------------------------------------------------------------------------- drawing helpers


def note(ax, text):
    """A panel without data: its message in the middle."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center",
            fontsize=11, color="0.35", style="italic", wrap=True)
    ax.set_yticks([])


def style_legend_handles(with_limits, with_truth=False):
    """The key to the line styles of panels (a)-(d) and the limit lines of (e)."""
    handles = [
        Line2D([], [], color="0.2", label="actual (task value)", **ACTUAL_STYLE),
    ]
    if with_truth:
        handles[0] = Line2D([], [], color="0.2", label="actual, controller's model",
                            **ACTUAL_STYLE)
        handles.append(Line2D([], [], color="0.2", label="actual, true (plant model)",
                              **TRUE_STYLE))
    handles += [
        Line2D([], [], color="0.2", label="commanded: filtered reference", **REFERENCE_STYLE),
        Line2D([], [], color="0.2", label="commanded: raw set-point", **SETPOINT_STYLE),
    ]
    if with_limits:
        handles.append(Line2D([], [], color="crimson", linestyle="--", linewidth=1.1,
                              label="thrust limits"))
    return handles


def plot_task_panel(ax, task, kind, title, what, time):
    """Commanded and actual components of one kind ("position" or "angle") of a task."""
    unit = "m" if kind == "position" else "deg"
    ax.set_title(f"{title} [{unit}]")
    ax.set_ylabel(f"{what} [{unit}]")
    if not task.present:
        note(ax, f"task '{task.name}' not in this run")
        return
    components = task.of_kind(kind)
    if not components:
        names = ", ".join(ANGLE_NAMES if kind == "angle" else POSITION_NAMES)
        note(ax, f"task '{task.name}' selects no {kind} components ({names})")
        return
    if task.value is None and task.reference is None and task.setpoint is None:
        note(ax, f"task '{task.name}': value / reference / set-point not in this run")
        return
    scale = np.degrees(1.0) if kind == "angle" else 1.0
    names = ANGLE_NAMES if kind == "angle" else POSITION_NAMES
    colour_handles = []
    for _, axis, column in components:
        colour = AXIS_COLOURS[axis]
        for series, style in ((task.setpoint, SETPOINT_STYLE), (task.reference, REFERENCE_STYLE),
                              (task.value, ACTUAL_STYLE), (task.value_plant, TRUE_STYLE)):
            if series is not None and column < series.shape[1]:
                ax.plot(time, scale * series[:, column], color=colour, **style)
        colour_handles.append(Line2D([], [], color=colour, linewidth=2.5, label=names[axis]))
    missing = [n for n, s in (("value", task.value), ("reference", task.reference),
                              ("set-point", task.setpoint)) if s is None]
    remarks = []
    if missing:
        remarks.append("not in this run: " + ", ".join(missing))
    if task.guessed:
        remarks.append("components not recorded: labels assume the first ones")
    if remarks:
        ax.text(0.01, 0.02, "; ".join(remarks), transform=ax.transAxes,
                fontsize=8, color="0.4", style="italic")
    # The line styles (actual / reference / set-point) are explained once, under the title.
    ax.legend(handles=colour_handles, loc="best", fontsize=8.5, ncol=len(colour_handles),
              framealpha=0.85, handlelength=1.6, columnspacing=1.2)
    widen_flat_axis(ax, 1.0 if kind == "angle" else 0.1)


def widen_flat_axis(ax, half_span):
    """A constant trace gets +-half_span around it instead of matplotlib's +-0.05."""
    low, high = ax.dataLim.intervaly
    if np.isfinite(low) and np.isfinite(high) and high - low < 1e-9 * max(1.0, abs(high)):
        centre = 0.5 * (low + high)
        ax.set_ylim(centre - half_span, centre + half_span)


def actuator_colours(count):
    cmap = plt.get_cmap("tab10" if count <= 10 else "tab20")
    return [cmap(i % cmap.N) for i in range(count)]


def plot_actuator_panel(ax, time, data, names, title, what, unit, limits=None,
                        fit_to_data=False, missing_what=""):
    ax.set_title(f"{title} [{unit}]")
    ax.set_ylabel(f"{what} [{unit}]")
    if data is None:
        note(ax, f"{missing_what} not in this run")
        return
    if data.shape[1] == 0:
        note(ax, f"no {missing_what.split('/')[-1].replace('_', ' ')} channels in this robot")
        return
    for column, (name, colour) in enumerate(zip(names, actuator_colours(data.shape[1]))):
        ax.plot(time, data[:, column], color=colour, linewidth=1.2, label=name)
    finite = data[np.isfinite(data)]
    peak = float(np.max(np.abs(finite))) if finite.size else 0.0
    if limits is not None and limits.size:
        levels = np.unique(np.abs(limits[np.isfinite(limits) & (limits > 0)]))
        off_scale = bool(fit_to_data and levels.size and peak < float(levels.max()))
        for level in levels:
            suffix = " (off scale)" if off_scale and level > peak * 1.15 else ""
            ax.axhline(level, color="crimson", linestyle="--", linewidth=1.1,
                       label=f"±{level:g} {unit} limit{suffix}")
            ax.axhline(-level, color="crimson", linestyle="--", linewidth=1.1)
        if levels.size:
            top = float(levels.max())
            if fit_to_data and peak < top:
                span = peak * 1.15 if peak > 0 else 1.0
                ax.set_ylim(-span, span)
            else:
                span = max(top, peak) * 1.4  # headroom for the legend above the limit
                ax.set_ylim(-span, span)
    else:
        widen_flat_axis(ax, 1.0)
    if peak == 0.0:
        ax.text(0.5, 0.3, "all zero in this run", transform=ax.transAxes, ha="center",
                fontsize=10, color="0.35", style="italic")
    ax.legend(loc="best", fontsize=7.5, ncol=4, framealpha=0.85, handlelength=1.5,
              columnspacing=1.0)


# --------------------------------------------------------------------------- the figure


def build_title(run_path, f):
    parts = [Path(run_path).stem]
    name = root_attr(f, "scenario_name")
    if name:
        parts.append(f"scenario {name}")
    controller = root_attr(f, "controller")
    if controller:
        parts.append(f"controller {controller}")
    status = root_attr(f, "status")
    if status:
        text = f"status {status}"
        end = f.attrs.get("end_time_s") if "end_time_s" in f.attrs else None
        if status != "completed":
            message = root_attr(f, "status_message")
            if end is not None:
                try:
                    text += f" at t = {float(np.asarray(end).reshape(-1)[0]):g} s"
                except (TypeError, ValueError):
                    pass
            if message:
                # Solver messages can be long (CVODE repeats its warnings): the first clause.
                message = message.split(";")[0]
                if len(message) > 90:
                    message = message[:87] + "..."
                text += f" ({message})"
        parts.append(text)
    return "  |  ".join(parts), (status not in (None, "completed"))


def make_figure(run_path, f, args):
    time_raw = read_array(f, "/time")
    if time_raw is None or time_raw.ndim != 1 or time_raw.size == 0:
        raise RunFileError("no usable /time dataset (is this an aiauv-sim run file?)")
    window = Window(time_raw, args.tmin, args.tmax)
    if window.time.size == 0:
        raise RunFileError(
            f"no samples in the time window (the run spans {np.nanmin(time_raw):g} to "
            f"{np.nanmax(time_raw):g} s)")
    time = window.time
    texts = text_sources(f)

    centre = load_task(f, "centre_pose", "link_pose", texts, window)
    front = load_task(f, "front_orientation", "link_orientation", texts, window)
    back = load_task(f, "back_orientation", "link_orientation", texts, window)

    fig, axes = plt.subplots(3, 2, figsize=(14, 10), sharex=True)
    (ax_a, ax_b), (ax_c, ax_d), (ax_e, ax_f) = axes

    plot_task_panel(ax_a, centre, "position", "(a) Centre link position", "position", time)
    plot_task_panel(ax_b, centre, "angle", "(b) Centre link orientation", "angle", time)
    plot_task_panel(ax_c, front, "angle", "(c) Front-end orientation", "angle", time)
    plot_task_panel(ax_d, back, "angle", "(d) Back-end orientation", "angle", time)

    thrust = window.cut(read_array(f, "/actuators/thrust"))
    limits = read_array(f, "/model/thrust_limits")
    k = thrust.shape[1] if thrust is not None else 0
    plot_actuator_panel(ax_e, time, thrust, read_names(f, "/model/thruster_names", k, "thruster"),
                        "(e) Thruster forces", "force", "N", limits=limits,
                        fit_to_data=args.fit_thrust, missing_what="/actuators/thrust")
    torque = window.cut(read_array(f, "/actuators/joint_torque"))
    n = torque.shape[1] if torque is not None else 0
    plot_actuator_panel(ax_f, time, torque, read_names(f, "/model/joint_names", n, "joint"),
                        "(f) Joint torques", "torque", "N m", missing_what="/actuators/joint_torque")

    for ax in axes.flat:
        ax.grid(True, linewidth=0.5, alpha=0.5)
        ax.set_xlim(time[0], time[-1] if time[-1] > time[0] else time[0] + 1.0)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")

    title, abnormal = build_title(run_path, f)
    title = textwrap.fill(title, width=140)  # a long status message must not run off the page
    fig.suptitle(title, fontsize=13, color="crimson" if abnormal else "black", y=0.995)
    with_limits = limits is not None and thrust is not None and bool(np.any(limits > 0))
    any_task = any(t.present for t in (centre, front, back))
    if any_task or with_limits:
        with_truth = any(t.present and t.value_plant is not None for t in (centre, front, back))
        handles = style_legend_handles(with_limits, with_truth)
        handles = handles if any_task else handles[-1:]
        fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=9.5,
                   frameon=False, bbox_to_anchor=(0.5, 0.965), handlelength=2.8)
    fig.tight_layout(rect=(0, 0, 1, 0.952))
    return fig


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="plot_run.py",
        description="Plot an aiauv-sim run file (HDF5, docs/output.md) as the paper's six "
                    "panels: centre link position and orientation, front- and back-end "
                    "orientation, thruster forces and joint torques. Needs h5py, numpy and "
                    "matplotlib: on this machine run it with /usr/bin/python3.",
        epilog="Exit codes: 0 written, 1 could not write the figure, 2 bad arguments or an "
               "unusable run file.")
    parser.add_argument("run", metavar="RUN.h5", help="run file written by aiauv-sim run")
    parser.add_argument("-o", "--output", metavar="FIG.png",
                        help="figure to write (default: RUN.png next to the run file); the "
                             "extension picks the format (png, pdf, svg, ...)")
    parser.add_argument("--tmin", type=float, metavar="S", help="start of the time window [s]")
    parser.add_argument("--tmax", type=float, metavar="S", help="end of the time window [s]")
    parser.add_argument("--dpi", type=float, default=120.0, help="resolution (default 120)")
    parser.add_argument("--fit-thrust", action="store_true",
                        help="scale panel (e) to the thrusts rather than to the ±limits")
    args = parser.parse_args(argv)
    if args.tmin is not None and args.tmax is not None and args.tmin >= args.tmax:
        parser.error("--tmin must be smaller than --tmax")
    if args.dpi <= 0:
        parser.error("--dpi must be positive")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    run = Path(args.run)
    output = Path(args.output) if args.output else run.with_suffix(".png")
    if not run.exists():
        sys.stderr.write(f"plot_run.py: {run}: no such file\n")
        return 2
    if not run.is_file():
        sys.stderr.write(f"plot_run.py: {run}: not a regular file\n")
        return 2
    try:
        f = h5py.File(run, "r")
    except OSError as exc:
        sys.stderr.write(f"plot_run.py: {run}: cannot read as HDF5: {exc}\n")
        return 2
    try:
        with f:
            fig = make_figure(run, f, args)
    except RunFileError as exc:
        sys.stderr.write(f"plot_run.py: {run}: {exc}\n")
        return 2
    except OSError as exc:  # a truncated or corrupt file surfaces while reading datasets
        sys.stderr.write(f"plot_run.py: {run}: cannot read: {exc}\n")
        return 2
    try:
        fig.savefig(output, dpi=args.dpi)
    except (OSError, ValueError) as exc:
        sys.stderr.write(f"plot_run.py: cannot write {output}: {exc}\n")
        return 1
    finally:
        plt.close(fig)
    print(output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

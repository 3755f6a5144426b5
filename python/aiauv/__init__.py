"""aiauv: aiauv-sim from Python: run files, runs in-process, laws, the model (docs/python.md).

    import aiauv
    run = aiauv.read_run("results/paper/fast/fig2_smc_fast.h5")
    run.status, run.time[-1]                      # 'completed', 160.0
    e = run.dataset("task_error", "centre_pose")  # a Dataset: .data (N x 6), .units, ...
    e.component_names                             # ['x', 'y', 'z', 'roll', 'pitch', 'yaw']
    aiauv.summary("run.h5")["peak_thrust_n"]      # the metrics of `aiauv-sim summary`
    robot = aiauv.Robot("configs/robots/eelume_table1.yaml")
    robot.mass_matrix(robot.state(joint_angles=[0.1] * 8))   # M(q), and bias, drag, B, ...
    run = aiauv.run("scenarios/paper/fig2_smc_fast.yaml", set={"duration_s": 10})

The file is read by the project's C++ reader (the extension aiauv._core), the same code as
`aiauv-sim summary` and `compare`.
"""
import os

import numpy as np

from . import _core, layout
from .compare import deviation
from .robot import InputError, LinkPose, NumericalError, Robot, load_robot
from .simulation import (INTERFACE_VERSION, LawInputs, OutputError, Signal, VelocityLaw,
                         load_scenario, run, run_many)

__version__ = _core.__version__
__all__ = ["Dataset", "Run", "RunFileError", "MissingRunFileError", "NotHdf5Error",
           "CorruptHdf5Error", "NotARunError", "read_run", "summary", "Robot", "load_robot",
           "LinkPose", "InputError", "NumericalError", "run", "run_many", "load_scenario",
           "VelocityLaw", "Signal", "LawInputs", "OutputError", "INTERFACE_VERSION", "layout",
           "deviation", "attr"]


class RunFileError(Exception):
    """A run file that cannot be read; `path` is the file, the message names it."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")
        self.path = path
        self.reason = reason


class MissingRunFileError(RunFileError, FileNotFoundError):
    """No such file."""


class NotHdf5Error(RunFileError):
    """The file exists but is not an HDF5 file (or not a regular file)."""


class CorruptHdf5Error(RunFileError):
    """The file starts as an HDF5 file but HDF5 cannot open it: truncated (a copy cut short,
    a run killed before its superblock was written) or corrupt."""


class NotARunError(RunFileError):
    """An HDF5 file that is not a run of aiauv-sim (no /time dataset or no status attribute)."""


def _reason(message, path):
    """The C++ reader's message ("HDF5: PATH: OBJECT: what") without the prefix and the path."""
    if message.startswith("HDF5: "):
        message = message[len("HDF5: "):]
    if message.startswith(path + ": "):
        message = message[len(path) + 2:]
    return message


def _call(function, path, *args, **kwargs):
    try:
        return function(path, *args, **kwargs)
    except _core.OpenError as e:
        if not os.path.lexists(path):
            raise MissingRunFileError(path, "no such file") from None
        raise NotHdf5Error(path, _reason(str(e), path)) from None
    except _core.CorruptError as e:
        raise CorruptHdf5Error(
            path, f"a truncated or corrupt HDF5 file ({_reason(str(e), path)})") from None
    except _core.Hdf5Error as e:
        raise RunFileError(path, _reason(str(e), path)) from None


def attr(attrs, name, convert=str):
    """An attribute of the dict `attrs` (a Run's, a group's or a Dataset's attributes) through
    `convert`, or None when it is absent or of a type `convert` does not take; a string array
    gives its first element to `str`."""
    value = attrs.get(name)
    if value is None:  # absent, or of a type the reader does not convert
        return None
    if convert is str and isinstance(value, (list, tuple)):
        return str(value[0]) if value else ""
    try:
        return convert(value)
    except (TypeError, ValueError, IndexError):  # an attribute of an unexpected type
        return None


class Dataset:
    """One dataset of a run file.

    data             numpy array: float64 as stored, int64 for integer datasets, an object
                     array of str for string datasets
    attrs            its attributes (str, float, int, or a list of str)
    units            its `units` attribute ("m, rad", "N"), or None
    description      its `description` attribute, or None
    component_names  the names of the columns (the last axis) of a time series: a task's
                     components, the thrusters, the joints, x y z, u v w p q r + joints, ...;
                     None where the file does not say (docs/python.md lists the rules)
    component_units  the unit of each column, or None where the file does not say
    """

    def __init__(self, path, data, attrs, component_names=None, component_units=None):
        self.path = path
        self.name = path.rsplit("/", 1)[-1]
        self.data = data
        self.attrs = attrs
        self.units = attrs.get("units")
        self.description = attrs.get("description")
        self.component_names = component_names
        self.component_units = component_units

    @property
    def shape(self):
        return self.data.shape

    def __array__(self, dtype=None):
        return self.data if dtype is None else self.data.astype(dtype)

    def __repr__(self):
        return f"Dataset({self.path!r}, shape={self.data.shape}, units={self.units!r})"


class Run:
    """One run file (docs/output.md): every attribute and group, and its datasets, all of them
    or those read_run(path, datasets=...) asked for.

    path        the file as given
    attrs       the root attributes: status, provenance, integrator counters, ...
    status      attrs["status"]: completed, failed, interrupted (running while it runs)
    status_message
    time        /time (s)
    datasets    {absolute path: Dataset} of the datasets read, sorted by path: every dataset
                of the file, or those asked for, /time and the fixed datasets of /model and
                /provenance
    file_datasets  the path of every dataset of the file, read or not, sorted
    groups      {absolute path: attributes} of every group but the root (the tasks' type,
                component_names, units, ...)
    tasks       the task names in the controller's stack order (stack_index), else by name
    provenance  the provenance root attributes and the /provenance datasets as str

    run.dataset("task_error", "centre_pose") is a Dataset by its key in the layout
    (aiauv.layout, docs/python.md), run[path] one by its path; one the file has but that was
    not read is a KeyError that says so. "/x" in run and run.has(key, task) say whether the
    file has one.
    run.provenance_yaml("scenario") is a provenance text parsed as YAML.
    """

    PROVENANCE_ATTRS = layout.attribute_names("provenance")

    def __init__(self, path, content):
        self.path = path
        self.attrs = content["attrs"]
        self.groups = content["groups"]
        self.file_datasets = tuple(content["paths"])
        self._in_file = frozenset(self.file_datasets)
        self.datasets = {}
        for p, (data, attrs) in content["datasets"].items():
            names, units = _components(p, data, attrs, content)
            self.datasets[p] = Dataset(p, data, attrs, names, units)
        self.status = self.attrs.get("status")
        self.status_message = self.attrs.get("status_message")
        self.time = self.datasets[layout.path("time")].data
        self.provenance = {k: self.attrs[k] for k in self.PROVENANCE_ATTRS if k in self.attrs}
        for p, d in self.datasets.items():
            entry, _ = layout.match(p)
            if entry is not None and entry["written_by"] == "runner":
                values = list(d.data.reshape(-1))
                self.provenance[d.name] = values[0] if d.name.endswith("_file") and values else values
        self.tasks = _task_order(content)
        self._parsed = {}

    def provenance_yaml(self, name):
        """The provenance text `name` ("scenario", "robot_file", "kinematic_control_file", ...)
        parsed with PyYAML's safe_load, once per run; None where the file does not hold it.
        Needs PyYAML (Debian: python3-yaml); a text that is not YAML raises yaml.YAMLError."""
        if name not in self._parsed:
            text = self.provenance.get(name)
            if text is not None and not isinstance(text, str):
                raise TypeError(f"{self.path}: provenance {name} is not one text")
            import yaml  # only here: reading a run needs numpy alone
            self._parsed[name] = None if text is None else yaml.safe_load(text)
        return self._parsed[name]

    def __getitem__(self, path):
        absolute = path if path.startswith("/") else "/" + path
        found = self.datasets.get(absolute)
        if found is not None:
            return found
        if absolute in self._in_file:
            raise KeyError(f"{self.path}: dataset {absolute} was not read (read_run was given "
                           "datasets= without it)")
        raise KeyError(f"{self.path}: no dataset {path}")

    def __contains__(self, path):
        return (path if path.startswith("/") else "/" + path) in self._in_file

    def get(self, path, default=None):
        return self[path] if path in self else default

    def dataset(self, key, task=None):
        """The dataset `key` of the layout ("task_error", "thrust", ...; aiauv.layout.DATASETS),
        of `task` for a task's dataset; a missing one, or one not read, is a KeyError naming
        the file."""
        return self[layout.path(key, task)]

    def has(self, key, task=None):
        """Whether the file holds the dataset `key` (of `task`), read or not."""
        return layout.path(key, task) in self._in_file

    def __repr__(self):
        return f"Run({self.path!r}, status={self.status!r}, samples={self.time.shape[0]})"


def _strings(content, path):
    entry = content["datasets"].get(path)
    return None if entry is None else [str(s) for s in entry[0].reshape(-1)]


def _per_block(units, count, split):
    """Column units from a units string: one unit for all, or "first, rest" for zeta order."""
    if not isinstance(units, str) or count is None:
        return None
    blocks = [u.strip() for u in units.split(",")]
    if len(blocks) == 1:
        return blocks * count
    if split is not None and len(blocks) == 2 and count >= split:
        return [blocks[0]] * split + [blocks[1]] * (count - split)
    return None


def _components(path, data, attrs, content):
    """Names and units of the last axis of a time series (docs/python.md, "Components"), by
    the rule the layout gives the dataset."""
    entry, task = layout.match(path)
    if data is None or data.ndim < 2 or (entry is not None and entry["kind"] != "series"):
        return None, _per_block(attrs.get("units"), None, None)
    count = data.shape[-1]
    units = attrs.get("units")
    rule = entry["components"] if entry is not None else None
    if rule is None:
        return None, _per_block(units, count, None)
    if rule["group_names_attribute"]:
        group = content["groups"].get(layout.group_path(layout.TASK_GROUP, task), {})
        names = group.get(rule["group_names_attribute"])
        column_units = group.get(rule["group_units_attribute"])
        if isinstance(column_units, list) and len(column_units) == count:
            return _checked(names, count), column_units
    elif rule["task_names"]:
        names = _task_order(content)
    elif not rule["names"] and len(rule["then"]) == 1:
        names = _strings(content, rule["then"][0])
    else:
        names = list(rule["names"])
        for source in rule["then"]:
            names += _strings(content, source) or []
    own = rule["units_attribute"]
    if own and isinstance(attrs.get(own), list) and len(attrs[own]) == count:
        return _checked(names, count), attrs[own]
    return _checked(names, count), _per_block(units, count, rule["unit_split"] or None)


def _task_order(content):
    """The task names in the controller's stack order (stack_index), else by name."""
    groups = content["groups"]
    prefix = layout.TASKS_GROUP + "/"
    index = layout.task_attribute("stack_index")
    tasks = [p[len(prefix):] for p in groups if p.startswith(prefix) and "/" not in p[len(prefix):]]
    return sorted(tasks, key=lambda t: (groups[prefix + t].get(index, 0), t))


def _checked(names, count):
    return list(names) if names is not None and len(names) == count else None


# Read with any choice of datasets: /time and the small fixed datasets without a task
# (/model: the names that give the series their component names; /provenance: the texts of
# Run.provenance), so that a Run of a few datasets has the same names and provenance as a
# whole one.
ALWAYS_READ = tuple(sorted(
    [layout.path("time")] + [d["path"] for d in layout.DATASETS.values()
                             if d["kind"] != "series" and layout.PLACEHOLDER not in d["path"]]))


def _dataset_paths(entries, argument):
    """{absolute path: how it was asked for} of read_run's `datasets` or `optional`: layout
    keys ("thrust"), (key, task) pairs and absolute paths ("/control/s")."""
    if isinstance(entries, (str, bytes)):
        raise TypeError(f"read_run: {argument} is a list of dataset keys, (key, task) pairs or "
                        f"absolute paths, not the string {entries!r}")
    out = {}
    for entry in entries:
        if isinstance(entry, str) and entry.startswith("/"):
            out.setdefault(entry, "")
            continue
        key, task = (entry, None) if isinstance(entry, str) else tuple(entry)
        if key not in layout.DATASETS:
            raise ValueError(f"read_run: {argument}: {key!r} is neither a dataset key of the "
                             "layout (aiauv.layout.DATASETS) nor an absolute path")
        out.setdefault(layout.path(key, task), f" as {key}" + (f" of task {task}" if task else ""))
    return out


def read_run(path, datasets=None, optional=()):
    """The run file `path` as a Run: every attribute and group, and every dataset, or with
    `datasets` only those (and ALWAYS_READ: /time, /model, /provenance).

    `datasets` and `optional` list layout keys ("tau_applied"), (key, task) pairs
    (("task_error", "centre_pose")) and absolute paths ("/control/s"); the file must have each
    of `datasets`, and `optional` ones are read when it has them. Datasets left out are not
    read from the file at all (nothing is inflated).

    Raises MissingRunFileError (no such file), NotHdf5Error (not an HDF5 file),
    CorruptHdf5Error (an HDF5 file that cannot be opened: truncated or corrupt), NotARunError
    (no /time dataset or no status attribute) or RunFileError (a dataset or attribute that
    cannot be read, a dataset of `datasets` that the file does not have); every one is a
    RunFileError naming the file. A key that is not the layout's is a ValueError."""
    path = os.fspath(path)
    if datasets is None:
        required = None
        content = _call(_core.read, path)
    else:
        required = _dataset_paths(datasets, "datasets")
        wanted = set(required) | set(_dataset_paths(optional, "optional")) | set(ALWAYS_READ)
        content = _call(_core.read, path, sorted(wanted))
    if layout.path("time") not in content["datasets"]:
        raise NotARunError(path, "not a run file of aiauv-sim (no /time dataset)")
    if "status" not in content["attrs"]:
        raise NotARunError(path, "not a run file of aiauv-sim (no status attribute)")
    for p, how in (required or {}).items():
        if p not in content["datasets"]:
            raise RunFileError(path, f"no dataset {p} (requested{how})")
    return Run(path, content)


def summary(path, **options):
    """The run metrics of `aiauv-sim summary` (docs/cli.md) as {column: value}, in the order
    of `summary --format csv`: str for text, int for counts, float for numbers (nan where the
    CSV cell is empty). Options as summary's: settle_band, settle_floor_m, settle_floor_rad,
    steady_window_s, min_segment_s. Raises a RunFileError as read_run does."""
    path = os.fspath(path)
    return _call(_core.summary, path, **options)

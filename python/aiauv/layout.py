"""The run file's layout (docs/output.md): the simulator's one table of datasets, groups and
attributes (include/aiauv/system/output_layout.hpp), as `aiauv-sim schema output` prints it.

    from aiauv import layout
    layout.path("task_error", "centre_pose")     # '/tasks/centre_pose/error'
    layout.DATASETS["thrust"]["units_rule"]      # 'actuators'
    layout.match("/tasks/a/value")               # (the task_value entry, 'a')

Scripts name datasets by these keys (Run.dataset, Run.has) and never spell a path.
"""
import json

from . import _core

LAYOUT = json.loads(_core.output_layout())
PLACEHOLDER = LAYOUT["task_placeholder"]
DATASETS = {d["key"]: d for d in LAYOUT["datasets"]}
GROUPS = {g["path"]: g for g in LAYOUT["groups"]}
ATTRIBUTES = LAYOUT["attributes"]
_BY_PATH = {d["path"]: d for d in LAYOUT["datasets"] if PLACEHOLDER not in d["path"]}
_PATTERNS = [(d["path"].split(PLACEHOLDER), d) for d in LAYOUT["datasets"]
             if PLACEHOLDER in d["path"]]


def path(key, task=None):
    """The path of the dataset `key`; `task` fills a task's place ("/tasks/<task>/error")."""
    pattern = DATASETS[key]["path"]
    if PLACEHOLDER in pattern:
        if not task:
            raise ValueError(f"dataset {key} ({pattern}) needs a task name")
        return pattern.replace(PLACEHOLDER, task)
    if task:
        raise ValueError(f"dataset {key} ({pattern}) takes no task name")
    return pattern


def match(dataset_path):
    """(entry, task) of the layout's dataset at `dataset_path`, task None for a path without
    one; (None, None) for a path the layout does not declare (a plug-in law's signal)."""
    entry = _BY_PATH.get(dataset_path)
    if entry is not None:
        return entry, None
    for (head, tail), entry in _PATTERNS:
        if (dataset_path.startswith(head) and dataset_path.endswith(tail)
                and len(dataset_path) > len(head) + len(tail)):
            task = dataset_path[len(head):len(dataset_path) - len(tail)]
            if "/" not in task:
                return entry, task
    return None, None


def group_path(pattern, task=None):
    """A group's path ("/tasks", "/tasks/<task>" with `task`)."""
    if pattern not in GROUPS:
        raise KeyError(f"no group {pattern} in the layout")
    return pattern.replace(PLACEHOLDER, task) if task else pattern


def attribute_names(section, obj="/"):
    """The attributes of a section ("status", "provenance", "integrator", "task", "dataset")
    on an object ("/" for the root) in the layout's order."""
    return tuple(a["name"] for a in ATTRIBUTES if a["section"] == section and a["object"] == obj)


TASK_GROUP = next(g for g in GROUPS if PLACEHOLDER in g)   # "/tasks/<task>"
TASKS_GROUP = TASK_GROUP.rsplit("/", 1)[0]                   # "/tasks"


def task_attribute(name):
    """The name of a task group's attribute, checked against the layout ("component_names")."""
    if name not in attribute_names("task", TASK_GROUP):
        raise KeyError(f"no task attribute {name} in the layout")
    return name

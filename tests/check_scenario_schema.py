#!/usr/bin/env python3
"""The JSON Schema of scenario files (`aiauv-sim schema scenario`, docs/scenario.md) against the
shipped files and a set of wrong ones, with Debian's python3-jsonschema:

- the schema is a valid draft 2020-12 schema;
- every scenario under scenarios/ and examples/ validates, and so does every controller and
  task file under configs/ against the schema of the section it holds;
- each wrong scenario below (a section's key, a task's, its type's, its filter's, a set-point's
  or an open-loop schedule's) fails at the expected path with the expected keyword, and the
  loader (`aiauv-sim validate`) refuses it at the same key path (exit code 3).

YAML is read as the YAML language server reads it (YAML 1.2's core schema: 1e-3 is a number,
`yes` a string), not with PyYAML's YAML 1.1 rules.

    tests/check_scenario_schema.py build/aiauv-sim
"""
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

import jsonschema
import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML's safe loader with the implicit types of YAML 1.2's core schema."""


Yaml12Loader.yaml_implicit_resolvers = {}
for tag, pattern, first in [
    ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
    ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", list("-+0123456789")),
    ("tag:yaml.org,2002:float",
     r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
     r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", list("-+.0123456789")),
]:
    Yaml12Loader.add_implicit_resolver(tag, re.compile(pattern), first)


def load(path_or_text, is_text=False):
    text = path_or_text if is_text else pathlib.Path(path_or_text).read_text(encoding="utf-8")
    return yaml.load(text, Loader=Yaml12Loader)


def yaml_files(*dirs):
    for d in dirs:
        yield from sorted((ROOT / d).rglob("*.yaml"))


def exported_schema(exe, kind):
    """The JSON Schema `aiauv-sim schema KIND` prints, checked as draft 2020-12, and its validator."""
    out = subprocess.run([exe, "schema", kind], capture_output=True, text=True, check=True)
    schema = json.loads(out.stdout)
    jsonschema.Draft202012Validator.check_schema(schema)
    return schema, jsonschema.Draft202012Validator(schema)


def loader_problem(command, label, key_path, after=":.", env=None):
    """None when the loader run by `command` exits 3 naming `key_path` (followed by one of the
    characters `after`), else what it did instead."""
    r = subprocess.run(command, capture_output=True, text=True, env=env)
    if r.returncode == 3 and re.search(rf" {re.escape(key_path)}[{re.escape(after)}]", r.stderr):
        return None
    return f"{label}: the loader exits {r.returncode} with {r.stderr.strip()!r}, expected 3 at {key_path}"


BASE = """name: probe
robot: robots/eelume_table1.yaml
duration_s: 1.5
"""

TASK = "{name: a, type: joint_configuration, gain: [1], priority: 1, setpoints: []}"


def task(change="", add=""):
    """kinematic_control with one valid task, a key of it replaced (change: 'key: value') or
    one added (add: ', key: value')."""
    keys = {"name": "a", "type": "joint_configuration", "components": "[joint1]", "gain": "[1]",
            "priority": "1", "setpoints": "[{time_s: 0, value: [0]}]"}
    if change:
        key, value = change.split(": ", 1)
        keys[key] = value
    body = ", ".join(f"{k}: {v}" for k, v in keys.items())
    return "kinematic_control: {tasks: [{" + body + add + "}]}\n"


TASK_PATH = ["kinematic_control", "tasks", 0]

# (what is added to BASE or replaces it, the path the schema reports, its keyword, the loader's
# key path in its message)
WRONG = [
    ("duraton_s: 3\n", [], "additionalProperties", "duraton_s"),
    ("integrator: {rtol: 0}\n", ["integrator", "rtol"], "exclusiveMinimum", "integrator.rtol"),
    ("integrator: {method: rk5}\n", ["integrator", "method"], "enum", "integrator.method"),
    ("integrator: {max_order: 13}\n", ["integrator", "max_order"], "maximum", "integrator.max_order"),
    ("integrator: {max_num_steps: 1.5}\n", ["integrator", "max_num_steps"], "type",
     "integrator.max_num_steps"),
    ("control_timing: {mode: sometimes}\n", ["control_timing", "mode"], "enum", "control_timing.mode"),
    ("output: {compression: 12}\n", ["output", "compression"], "maximum", "output.compression"),
    ("output: {links: 1}\n", ["output", "links"], "type", "output.links"),
    ("output: {rate: 10}\n", ["output"], "additionalProperties", "output.rate"),
    ("control_timing: {mode: sampled}\nmeasurement_noise: {orientation_rad: {deg: -1}}\n",
     ["measurement_noise", "orientation_rad"], None, "measurement_noise.orientation_rad"),
    ("actuator_dynamics: {}\n", ["actuator_dynamics"], "required",
     "actuator_dynamics.thruster_time_constant_s"),
    ("actuator_dynamics: {thruster_time_constant_s: -1}\n",
     ["actuator_dynamics", "thruster_time_constant_s"], None,
     "actuator_dynamics.thruster_time_constant_s"),
    ("divergence_guard: {max_distance_m: nowhere}\n", ["divergence_guard", "max_distance_m"], None,
     "divergence_guard.max_distance_m"),
    ("divergence_guard: {max_joint_rate_rad_s: {deg: 3}}\n",
     ["divergence_guard", "max_joint_rate_rad_s"], None, "divergence_guard.max_joint_rate_rad_s"),
    ("controller: {type: smcc}\n", ["controller", "type"], "enum", "controller.type"),
    ("kinematic_control: {damping_max: -1, tasks: [" + TASK + "]}\n",
     ["kinematic_control", "damping_max"], None, "kinematic_control.damping_max"),
    ("kinematic_control: {null_space: stack, tasks: [" + TASK + "]}\n",
     ["kinematic_control", "null_space"], None, "kinematic_control.null_space"),
    ("kinematic_control: {tasks: [{name: a, type: joint, gain: [1], priority: 1, setpoints: []}]}\n",
     ["kinematic_control", "tasks", 0, "type"], None, "kinematic_control.tasks[0].type"),
    # A task (its keys and its type's), its filter and its set-point knots.
    (task(add=", gian: [1]"), TASK_PATH, "additionalProperties", "kinematic_control.tasks[0].gian"),
    (task(add=", link: link5"), TASK_PATH + ["link"], "not", "kinematic_control.tasks[0].link"),
    (task(add=", library: x.so"), TASK_PATH + ["library"], "not",
     "kinematic_control.tasks[0].library"),
    (task("type: link_pose", ", components: [yaw]").replace("components: [joint1], ", ""),
     TASK_PATH, "required", "kinematic_control.tasks[0].link"),
    (task("name: a b"), TASK_PATH + ["name"], "pattern", "kinematic_control.tasks[0].name"),
    (task("gain: [0]"), TASK_PATH + ["gain", 0], "exclusiveMinimum",
     "kinematic_control.tasks[0].gain[0]"),
    (task("priority: 0"), TASK_PATH + ["priority"], "minimum", "kinematic_control.tasks[0].priority"),
    (task("components: [joint1, joint1]"), TASK_PATH + ["components"], "uniqueItems",
     "kinematic_control.tasks[0].components[1]"),
    (task(add=", interpolation: cubic"), TASK_PATH + ["interpolation"], "enum",
     "kinematic_control.tasks[0].interpolation"),
    (task(add=", filter: {natural_frequency_rad_s: 1, dampng: 1}"), TASK_PATH + ["filter"], None,
     "kinematic_control.tasks[0].filter.dampng"),
    (task(add=", filter: {damping: 1}"), TASK_PATH + ["filter"], None,
     "kinematic_control.tasks[0].filter.natural_frequency_rad_s"),
    (task(add=", filter: {natural_frequency_rad_s: 1e5}"),
     TASK_PATH + ["filter", "natural_frequency_rad_s"], None,
     "kinematic_control.tasks[0].filter.natural_frequency_rad_s"),
    (task(add=", filter: {natural_frequency_rad_s: 1, max_velocity: 0}"),
     TASK_PATH + ["filter", "max_velocity"], None, "kinematic_control.tasks[0].filter.max_velocity"),
    (task("setpoints: [{time_s: -1, value: [0]}]"), TASK_PATH + ["setpoints", 0, "time_s"],
     "minimum", "kinematic_control.tasks[0].setpoints[0].time_s"),
    (task("setpoints: [{time_s: 0, value: [0], t: 1}]"), TASK_PATH + ["setpoints", 0],
     "additionalProperties", "kinematic_control.tasks[0].setpoints[0].t"),
    (task("setpoints: [{value: [0]}]"), TASK_PATH + ["setpoints", 0], "required",
     "kinematic_control.tasks[0].setpoints[0].time_s"),
    # open_loop and its schedules.
    ("open_loop: {thrust: []}\n", ["open_loop"], "additionalProperties", "open_loop.thrust"),
    ("open_loop: {interpolation: cubic}\n", ["open_loop", "interpolation"], "enum",
     "open_loop.interpolation"),
    ("open_loop: {thrust_n: [{time_s: 0, value: [0, 0, 0, 0, 0, 0, 1e16]}]}\n",
     ["open_loop", "thrust_n", 0, "value", 6], "maximum", "open_loop.thrust_n[0].value[6]"),
    ("open_loop: {joint_torque_nm: [{value: [0, 0, 0, 0, 0, 0, 0, 0]}]}\n",
     ["open_loop", "joint_torque_nm", 0], "required", "open_loop.joint_torque_nm[0].time_s"),
]

SMC = "{k: 50, k_d: 30, phi: 0.07}"
GSTA = "{beta: 80, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1, alpha_m: 0.005, k1_0: 0.4"

# The controller section: each type's gains (its declared schema), the keys a type refuses or
# requires, the allocation and the settings.
WRONG_CONTROLLER = [
    ("controller: {type: smc, gains: {k: 50, k_d: 30, phi: 0}}\n",
     ["controller", "gains", "phi"], None, "controller.gains.phi"),
    ("controller: {type: smc, gains: {k: 50, k_d: 30, phii: 0.07}}\n", ["controller", "gains"],
     "additionalProperties", "controller.gains.phii"),
    ("controller: {type: smc, gains: {k: [50, x], k_d: 30, phi: 0.07}}\n",
     ["controller", "gains", "k"], None, "controller.gains.k"),
    ("controller: {type: pid, gains: {k_p: 1, k_i: 1}}\n", ["controller", "gains"], "required",
     "controller.gains.k_d"),
    ("controller: {type: pid, gains: {k_p: 1, k_i: -1, k_d: 0}}\n", ["controller", "gains", "k_i"],
     None, "controller.gains.k_i"),
    ("controller: {type: feedback_linearisation, gains: {k_p: 10, kp: 3}}\n",
     ["controller", "gains"], "additionalProperties", "controller.gains.kp"),
    ("controller: {type: gsta, gains: " + GSTA + ", sign: sharp}}\n",
     ["controller", "gains", "sign"], "enum", "controller.gains.sign"),
    ("controller: {type: gsta, gains: {beta: 80}}\n", ["controller", "gains"], "required",
     "controller.gains.epsilon"),
    ("controller: {type: smc}\n", ["controller"], "required", "controller"),
    ("controller: {type: plugin}\n", ["controller"], "required", "controller"),
    ("controller: {type: kinematic_only, gains: {k_p: 1}}\n", ["controller", "gains"], "not",
     "controller.gains"),
    ("controller: {type: open_loop, allocation: {mode: ideal}}\n", ["controller", "allocation"],
     "not", "controller.allocation"),
    ("controller: {type: open_loop, zeta_r_dot: exact}\n", ["controller", "zeta_r_dot"], "not",
     "controller.zeta_r_dot"),
    ("controller: {type: pid, library: law.so, gains: {k_p: 1, k_i: 0, k_d: 0}}\n",
     ["controller", "library"], "not", "controller.library"),
    ("controller: {type: smc, gains: " + SMC + ", allocation: {mode: dampd}}\n",
     ["controller", "allocation", "mode"], "enum", "controller.allocation.mode"),
    ("controller: {type: smc, gains: " + SMC + ", allocation: {damping: -1}}\n",
     ["controller", "allocation", "damping"], "minimum", "controller.allocation.damping"),
    ("controller: {type: smc, gains: " + SMC + ", allocation: {singular_threshold: 0}}\n",
     ["controller", "allocation", "singular_threshold"], "exclusiveMinimum",
     "controller.allocation.singular_threshold"),
    ("controller: {type: smc, gains: " + SMC + ", allocation: {threshold: 1}}\n",
     ["controller", "allocation"], "additionalProperties", "controller.allocation.threshold"),
    ("controller: {type: smc, gains: " + SMC + ", restoring_compensation: sometimes}\n",
     ["controller", "restoring_compensation"], None, "controller.restoring_compensation"),
    ("controller: {type: pid, gains: {k_p: 1, k_i: 0, k_d: 0}, zeta_r_dot: central}\n",
     ["controller", "zeta_r_dot"], "enum", "controller.zeta_r_dot"),
    ("controller: {type: python, gains: {k: []}}\n", ["controller", "gains", "k"], None,
     "controller.gains.k"),
    ("controller: {type: python, gains: {k: 1.0e13}}\n", ["controller", "gains", "k"], None,
     "controller.gains.k"),
]


def deepest(error):
    """The most specific error: inside anyOf, the branch that got furthest."""
    best = jsonschema.exceptions.best_match([error])
    while best.context:
        # Of "a file reference or the section", the branch of the value's own type is the one
        # meant: a section's errors, not "is not of type 'string'".
        meant = [e for e in best.context if e.validator != "type" or e.path] or best.context
        best = jsonschema.exceptions.best_match(meant)
    return best


def main():
    exe = sys.argv[1]
    schema, validator = exported_schema(exe, "scenario")
    problems = []
    checked = 0

    def check(validator, document, name):
        nonlocal checked
        checked += 1
        for e in validator.iter_errors(document):
            problems.append(f"{name}: {'/'.join(map(str, e.absolute_path))}: {e.message}")

    for f in yaml_files("scenarios", "examples"):
        doc = load(f)
        if isinstance(doc, dict) and "duration_s" in doc:
            check(validator, doc, f.relative_to(ROOT))
    sections = {"controllers": schema["properties"]["controller"]["anyOf"][1],
                "tasks": schema["properties"]["kinematic_control"]["anyOf"][1]}
    for kind, section in sections.items():
        section_validator = jsonschema.Draft202012Validator(section)
        for f in yaml_files(f"configs/{kind}"):
            check(section_validator, load(f), f.relative_to(ROOT))

    env = dict(os.environ, AIAUV_CONFIG_PATH=str(ROOT / "configs"))
    with tempfile.TemporaryDirectory() as tmp:
        scenario = pathlib.Path(tmp, "wrong.yaml")
        for extra, path, keyword, key_path in WRONG + WRONG_CONTROLLER:
            text = BASE + extra
            label = extra.strip().replace("\n", "; ")
            errors = list(validator.iter_errors(load(text, True)))
            if not errors:
                problems.append(f"wrong file '{label}' validates against the schema")
                continue
            e = deepest(errors[0]) if len(errors) == 1 else deepest(max(errors, key=lambda x: len(x.path)))
            got = list(e.absolute_path)
            if got[: len(path)] != path or (keyword and e.validator != keyword):
                problems.append(f"wrong file '{label}': the schema fails at {got} ({e.validator}), "
                                f"expected {path} ({keyword})")
            scenario.write_text(text, encoding="utf-8")
            refusal = loader_problem([exe, "validate", str(scenario)], f"wrong file '{label}'",
                                     key_path, env=env)
            if refusal:
                problems.append(refusal)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 1
    print(f"scenario schema: {checked} shipped files valid, {len(WRONG + WRONG_CONTROLLER)} wrong "
          "files refused at their paths by the schema and the loader")
    return 0


if __name__ == "__main__":
    sys.exit(main())

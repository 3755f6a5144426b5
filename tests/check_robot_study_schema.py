#!/usr/bin/env python3
"""The JSON Schemas of robot, study and state files (`aiauv-sim schema robot|study|state`;
docs/robot-format.md, docs/sweeps.md) against the shipped files and a set of wrong ones, with
Debian's python3-jsonschema:

- the schema is a valid draft 2020-12 schema;
- every robot under configs/robots/ (every study under scenarios/studies/; every state file
  under configs/states/ and the initial_state of every scenario under scenarios/, examples/
  and tests/data/) validates;
- each wrong file below fails at the expected path with the expected keyword, and the loader
  refuses it at the same key path with exit code 3 (`aiauv-sim validate ROBOT`, `aiauv-sim
  sweep STUDY --plan DIR`, `aiauv-sim validate STATE --robot configs/robots/eelume_table1.yaml`).

YAML is read as the YAML language server reads it (YAML 1.2's core schema), as in
tests/check_scenario_schema.py.

    tests/check_robot_study_schema.py build/aiauv-sim robot
    tests/check_robot_study_schema.py build/aiauv-sim study
    tests/check_robot_study_schema.py build/aiauv-sim state
"""
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from check_scenario_schema import (ROOT, deepest, exported_schema, load,  # noqa: E402
                                   loader_problem, yaml_files)

ROBOT = """name: probe
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 10}
  - {name: b, parent: a, length_m: 1, radius_m: 0.1, mass_kg: 10, joint: {axis: [0, 0, 1]}}
"""
THRUSTERS = "thrusters:\n  - {link: a, position_m: [0, 0, 0], direction: [1, 0, 0]}\n"
STUDY = f"""scenario: {ROOT / 'scenarios/paper/fig2_smc_fast.yaml'}
"""
AXIS = "axes:\n  - {key: duration_s, values: [1, 2]}\n"
STATE_ROBOT = ROOT / "configs/robots/eelume_table1.yaml"
ZETA = "velocity: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n"

# (the file's text, the path the schema reports (None: the schema accepts the file), its keyword
# or None for any, the loader's key path in its message)
WRONG = {
    "robot": [
        (ROBOT + "thruster: []\n", [], "additionalProperties", "thruster"),
        (ROBOT.replace("mass_kg: 10}\n  - {name: b", "mass: 10}\n  - {name: b"), ["links", 0],
         "additionalProperties", "links[0].mass"),
        (ROBOT + "fluid: {gravity_m_s2: 1e308}\n", ["fluid", "gravity_m_s2"], "maximum",
         "fluid.gravity_m_s2"),
        (ROBOT.replace("radius_m: 0.1, mass_kg: 10}\n", "radius_m: 0, mass_kg: 10}\n", 1),
         ["links", 0, "radius_m"], "minimum", "links[0].radius_m"),
        (ROBOT + "crossflow: {points: 2.5}\n", ["crossflow", "points"], "type", "crossflow.points"),
        (ROBOT + "crossflow: {lever_arm: physics}\n", ["crossflow", "lever_arm"], "enum",
         "crossflow.lever_arm"),
        (ROBOT.replace("axis: [0, 0, 1]", "axis: [0, 1]"), ["links", 1, "joint", "axis"],
         "minItems", "links[1].joint.axis"),
        (ROBOT.replace("axis: [0, 0, 1]", "axis: [0, 0, 1], rpy_rad: [0, 0, 90]"),
         ["links", 1, "joint", "rpy_rad"], None, "links[1].joint.rpy_rad"),
        (ROBOT + "hydrodynamics: {drag_surge: -1}\n", ["hydrodynamics", "drag_surge"], "minimum",
         "hydrodynamics.drag_surge"),
        (ROBOT + THRUSTERS.replace("direction:", "type: torque, max_torque_nm: 1, direction:"),
         ["thrusters", 0, "position_m"], "not", "thrusters[0].position_m"),
        (ROBOT + THRUSTERS.replace("direction:", "max_thrust_n: 0, direction:"),
         ["thrusters", 0, "max_thrust_n"], "exclusiveMinimum", "thrusters[0].max_thrust_n"),
        (ROBOT + THRUSTERS.replace("link: a", "link: '1.5'"), None, None, "thrusters[0].link"),
    ],
    "study": [
        (STUDY + AXIS + "axis: []\n", [], "additionalProperties", "axis"),
        (STUDY + AXIS.replace("values:", "relatve: true, values:"), ["axes", 0],
         "additionalProperties", "axes[0].relatve"),
        (STUDY + AXIS + "samples: 0\n", ["samples"], "minimum", "samples"),
        (STUDY + AXIS + "seed: 1.5\n", ["seed"], "type", "seed"),
        (STUDY + AXIS.replace("values:", "target: plants, values:"), ["axes", 0, "target"], "enum",
         "axes[0].target"),
        (STUDY + AXIS.replace("values: [1, 2]", "linspace: [1, 2, 0]"), ["axes", 0, "linspace", 2],
         "minimum", "axes[0].linspace[2]"),
        (STUDY + AXIS.replace("values: [1, 2]", "uniform: [1, 1e13]"), ["axes", 0, "uniform", 1],
         "maximum", "axes[0].uniform[1]"),
        (STUDY + AXIS.replace("values: [1, 2]", "values: [1, 2], uniform: [1, 2]"), ["axes", 0],
         "oneOf", "axes[0]"),
        (STUDY + AXIS.replace("values: [1, 2]", "values: 3"), ["axes", 0, "values"], "type",
         "axes[0].values"),
    ],
    "state": [
        ("position: [0, 0, 0]\norientation: [1, 0, 0, 0]\n", [], "additionalProperties",
         "orientation"),
        ("quaternion: [1, 0, 0, 0]\neuler: [0, 0, 0]\n", [], "not", "euler"),
        ("position: [0, 0, 2e6]\n", ["position", 2], "maximum", "position[2]"),
        ("quaternion: [1, 0, 0]\n", ["quaternion"], "minItems", "quaternion"),
        ("quaternion: [1, 0, 0, 0.1]\n", None, None, "quaternion"),
        ("euler: [0, 0, 90]\n", ["euler"], None, "euler[2]"),
        ("joint_angles: {deg: [0, 0, 0, 0, 0, 0, 0, 400]}\n", ["joint_angles"], None,
         "joint_angles.deg[7]"),
        ("velocity: [0, 0, 0]\n", ["velocity"], "minItems", "velocity"),
        (ZETA.replace("[0, 0, 0, 0,", "[0, 0, 0, {deg_s: 1e9},"), ["velocity", 3], None,
         "velocity[3].deg_s"),
        (ZETA.replace("[0, 0, 0, 0,", "[0, 0, {deg_s: 1}, 0,"), ["velocity", 2], "type",
         "velocity[2]"),
    ],
}

# The files the schema accepts but the loader must refuse (path None): a link reference '1.5' is
# a name (docs/robot-format.md, "Link references") that no link has; a quaternion of norm 1.005
# (the schema bounds each component, not the norm).


def leaves(errors):
    """Every error with the errors of anyOf/oneOf branches in its place: a wrong file fails at
    the expected path when one of them is there."""
    for e in errors:
        if e.context:
            yield from leaves(e.context)
        else:
            yield e


def main():
    exe, kind = sys.argv[1], sys.argv[2]
    _, validator = exported_schema(exe, kind)
    problems = []
    folder = {"robot": "configs/robots", "study": "scenarios/studies", "state": "configs/states"}
    shipped = [(f.relative_to(ROOT), load(f)) for f in sorted((ROOT / folder[kind]).glob("*.yaml"))]
    if kind == "state":
        for f in yaml_files("scenarios", "examples", "tests/data"):
            doc = load(f)
            if isinstance(doc, dict) and "initial_state" in doc:
                shipped.append((f"{f.relative_to(ROOT)}: initial_state", doc["initial_state"]))
    for name, document in shipped:
        for e in validator.iter_errors(document):
            problems.append(f"{name}: {'/'.join(map(str, e.absolute_path))}: {e.message}")
    if not shipped:
        problems.append(f"no shipped {kind} files found")
    with tempfile.TemporaryDirectory() as tmp:
        wrong = pathlib.Path(tmp, "wrong.yaml")
        for n, (text, path, keyword, key_path) in enumerate(WRONG[kind]):
            label = f"wrong {kind} {n} ({key_path})"
            errors = list(validator.iter_errors(load(text, True)))
            if path is None:
                if errors:
                    problems.append(f"{label}: the schema refuses it: {errors[0].message}")
            elif not errors:
                problems.append(f"{label} validates against the schema")
            elif not any(list(e.absolute_path)[: len(path)] == path and
                         (keyword is None or e.validator == keyword) for e in leaves(errors)):
                e = deepest(max(errors, key=lambda x: len(x.path)))
                problems.append(f"{label}: the schema fails at {list(e.absolute_path)} "
                                f"({e.validator}: {e.message}), expected {path} ({keyword})")
            wrong.write_text(text, encoding="utf-8")
            plan = str(pathlib.Path(tmp, f"plan{n}"))
            command = {"robot": [exe, "validate", str(wrong)],
                       "study": [exe, "sweep", str(wrong), "--plan", plan],
                       "state": [exe, "validate", str(wrong), "--robot", str(STATE_ROBOT)]}[kind]
            refusal = loader_problem(command, label, key_path, after=":.[")
            if refusal:
                problems.append(refusal)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 1
    print(f"{kind} schema: {len(shipped)} shipped files valid, {len(WRONG[kind])} wrong files "
          "refused at their paths by the schema and the loader")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""aiauv.Robot against `aiauv-sim inspect --json` (every term to the printed 17 digits), the
properties of its terms, forward dynamics, link Jacobians and its errors."""
import json
import os

import numpy as np
import pytest

import aiauv
from conftest import ROOT, run_sim

ROBOTS = os.path.join(ROOT, "configs", "robots")
STATES = os.path.join(ROOT, "configs", "states")


def robot_path(name):
    return os.path.join(ROBOTS, name + ".yaml")


def inspect_json(robot, state=None):
    args = ["inspect", robot, "--json"] + (["--state", str(state)] if state else [])
    return json.loads(run_sim(*args).stdout)


def random_state(robot, seed):
    rng = np.random.default_rng(seed)
    return {"joint_angles": rng.uniform(-0.8, 0.8, robot.num_joints),
            "position": rng.uniform(-3, 3, 3),
            "euler": rng.uniform(-0.6, 0.6, 3),
            "velocity": rng.uniform(-0.3, 0.3, robot.num_velocities)}


def write_state(path, state):
    """A state file with the values' shortest round-trip text, so the loader reads them back
    bit for bit."""
    with open(path, "w") as f:
        for key, value in state.items():
            f.write(f"{key}: [{', '.join(repr(float(x)) for x in value)}]\n")
    return str(path)


def assert_bitwise(got, want, what):
    want = np.asarray(want, dtype=np.float64)
    assert got.shape == want.shape, what
    assert np.array_equal(got, want), f"{what}: largest difference {np.max(np.abs(got - want))}"


def assert_equals_inspect(robot, state, expected):
    assert expected["robot"] == robot.name and expected["base_link"] == robot.base_link
    assert expected["num_joints"] == robot.num_joints
    assert expected["num_thrusters"] == robot.num_thrusters
    assert_bitwise(robot.mass_matrix(state), expected["M"], "M")
    assert_bitwise(robot.bias(state), expected["bias"], "bias")
    assert_bitwise(robot.drag(state), expected["drag"], "drag")
    assert_bitwise(robot.restoring(state), expected["restoring"], "restoring")
    assert_bitwise(robot.actuation_matrix(state), expected["B"], "B")
    poses = robot.link_poses(state)
    assert [p.name for p in poses] == [link["name"] for link in expected["links"]]
    for pose, link in zip(poses, expected["links"]):
        assert_bitwise(pose.position, link["position"], pose.name + " position")
        assert_bitwise(pose.rotation, link["rotation"], pose.name + " rotation")
        assert_bitwise(pose.euler, link["euler"], pose.name + " euler")


@pytest.mark.parametrize("name", sorted(f[:-5] for f in os.listdir(ROBOTS) if f.endswith(".yaml")))
def test_every_term_equals_inspect_at_the_rest_pose(sim, name):
    robot = aiauv.Robot(robot_path(name))
    assert_equals_inspect(robot, None, inspect_json(robot_path(name)))


@pytest.mark.parametrize("name", ["eelume_table1", "bluerov2_heavy_arm6", "hexarotor_arm3",
                                  "dual_arm_space_robot"])
def test_every_term_equals_inspect_at_a_moving_state(sim, work, name):
    robot = aiauv.load_robot(robot_path(name))
    values = random_state(robot, seed=len(name))
    state_file = write_state(work / f"state_{name}.yaml", values)
    expected = inspect_json(robot_path(name), state_file)
    # The same state from the file, from a dict and from state(): the same numbers.
    assert_equals_inspect(robot, state_file, expected)
    assert_equals_inspect(robot, values, expected)
    assert_equals_inspect(robot, robot.state(**values), expected)
    assert np.any(robot.bias(values) != 0)
    if name in ("eelume_table1", "bluerov2_heavy_arm6"):  # in water: drag
        assert np.any(robot.drag(values) != 0)


def test_a_shipped_state_file_and_a_quaternion(sim):
    path = robot_path("eelume_table1")
    robot = aiauv.Robot(path)
    state_file = os.path.join(STATES, "bent_moving.yaml")
    expected = inspect_json(path, state_file)
    assert_equals_inspect(robot, state_file, expected)
    s = robot.load_state(state_file)
    # The loader's quaternion, given back as a quaternion: the same state.
    again = robot.state(joint_angles=s.joint_angles, position=s.position,
                        quaternion=s.quaternion, velocity=s.velocity)
    assert_equals_inspect(robot, again, expected)


@pytest.mark.parametrize("name", ["eelume_table1", "bluerov2_heavy_arm6", "hexarotor_arm3"])
def test_mass_matrix_symmetric_positive_definite(name):
    robot = aiauv.Robot(robot_path(name))
    for seed in range(5):
        M = robot.mass_matrix(random_state(robot, seed))
        assert M.shape == (robot.num_velocities,) * 2
        assert np.allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
        assert np.linalg.eigvalsh(0.5 * (M + M.T)).min() > 0
        np.linalg.cholesky(M)


@pytest.mark.parametrize("name", ["eelume_table1", "bluerov2_heavy_arm6", "dual_arm_space_robot"])
def test_forward_dynamics_solves_the_equations_of_motion(name):
    robot = aiauv.Robot(robot_path(name))
    rng = np.random.default_rng(7)
    for seed in range(3):
        s = robot.state(**random_state(robot, seed))
        u = rng.uniform(-20, 20, robot.num_inputs)
        zeta_dot = robot.forward_dynamics(s, u)
        M, n, B = robot.mass_matrix(s), robot.nonlinear(s), robot.actuation_matrix(s)
        assert_close = lambda a, b: np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)
        assert_close(zeta_dot, np.linalg.solve(M, B @ u - n))
        assert_close(M @ zeta_dot + n, B @ u)
        assert_close(n, robot.bias(s) + robot.drag(s) + robot.restoring(s))
        tau = rng.uniform(-5, 5, robot.num_velocities)
        assert_close(robot.forward_dynamics(s, tau=tau), np.linalg.solve(M, tau - n))
    # u = 0: the unforced motion.
    s = robot.state(**random_state(robot, 11))
    np.testing.assert_allclose(robot.forward_dynamics(s),
                               np.linalg.solve(robot.mass_matrix(s), -robot.nonlinear(s)),
                               rtol=1e-9, atol=1e-9)


def vee_of_skew(W):
    return np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2


def test_link_jacobian_gives_the_link_twist():
    """J zeta against central differences of the link poses: along joint rates (base fixed)
    and along a pure base translation, whose configuration change is exact."""
    robot = aiauv.Robot(robot_path("eelume_table1"))
    values = random_state(robot, 3)
    rng = np.random.default_rng(5)
    h = 1e-6
    q_dot = rng.uniform(-1, 1, robot.num_joints)
    base = robot.state(euler=values["euler"], position=values["position"])
    R_base = robot.link_poses(base)[robot.link_index(robot.base_link)].rotation
    v_base = rng.uniform(-1, 1, 3)
    cases = [
        (np.concatenate([np.zeros(6), q_dot]),
         lambda t: dict(values, joint_angles=values["joint_angles"] + t * q_dot)),
        (np.concatenate([v_base, np.zeros(3 + robot.num_joints)]),
         lambda t: dict(values, position=values["position"] + t * (R_base @ v_base))),
    ]
    for zeta, at in cases:
        for link in range(robot.num_links):
            plus = robot.link_poses(at(h))[link]
            minus = robot.link_poses(at(-h))[link]
            pose = robot.link_poses(at(0.0))[link]
            v = pose.rotation.T @ (plus.position - minus.position) / (2 * h)
            w = vee_of_skew(pose.rotation.T @ (plus.rotation - minus.rotation) / (2 * h))
            J = robot.link_jacobian(robot.link_names[link], at(0.0))
            assert J.shape == (6, robot.num_velocities)
            np.testing.assert_allclose(J @ zeta, np.concatenate([v, w]), atol=1e-7)
    # A point on a link: the link's twist carried to it, v + w x r.
    r = np.array([0.1, -0.05, 0.02])
    J, Jp = robot.link_jacobian(4, values), robot.link_jacobian(4, values, point=r)
    zeta = values["velocity"]
    nu = J @ zeta
    np.testing.assert_allclose(Jp @ zeta, np.concatenate([nu[:3] + np.cross(nu[3:], r), nu[3:]]),
                               atol=1e-12)
    with pytest.raises(KeyError, match="no link 'fin'"):
        robot.link_jacobian("fin")
    with pytest.raises(IndexError):
        robot.link_jacobian(robot.num_links)


def test_a_bad_robot_file_raises_the_input_error_of_the_loader(sim, work):
    with open(robot_path("bluerov2_heavy_arm6")) as f:
        text = f.read()
    bad = work / "bad_robot.yaml"
    bad.write_text(text.replace("mass_kg: 13.5", "mass_kg: -1", 1))
    line = text[:text.index("mass_kg: 13.5")].count("\n") + 1
    with pytest.raises(aiauv.InputError) as raised:
        aiauv.Robot(bad)
    e = raised.value
    assert isinstance(e, ValueError)
    assert e.file == str(bad) and e.key_path == "links[0].mass_kg" and e.line == line
    assert "must be positive" in e.reason
    assert str(e) == f"{bad}:{line}: links[0].mass_kg: {e.reason}"
    # The message of the command line, word for word.
    done = run_sim("inspect", str(bad), check_codes=(3,))
    assert str(e) in done.stderr
    with pytest.raises(aiauv.InputError, match="bad_robot.yaml"):
        aiauv.load_robot(str(bad))
    missing = work / "no_such_robot.yaml"
    with pytest.raises(aiauv.InputError) as raised:
        aiauv.Robot(missing)
    assert raised.value.file == str(missing)


def test_a_bad_state(work):
    robot = aiauv.Robot(robot_path("eelume_table1"))
    with pytest.raises(ValueError, match="joint_angles: expected 8 entries, got 3"):
        robot.mass_matrix({"joint_angles": [0, 0, 0]})
    with pytest.raises(ValueError, match="either quaternion or euler"):
        robot.state(quaternion=[1, 0, 0, 0], euler=[0, 0, 0])
    with pytest.raises(ValueError, match="unit norm"):
        robot.state(quaternion=[1, 0.1, 0, 0])
    with pytest.raises(ValueError, match="velocity: not finite"):
        robot.bias({"velocity": [np.nan] + [0] * 13})
    with pytest.raises(ValueError, match="unknown state keys"):
        robot.bias({"joint_angle": [0] * 8})
    with pytest.raises(ValueError, match="u: expected 15 entries"):
        robot.forward_dynamics(None, u=[0] * 7)
    bad_state = work / "bad_state.yaml"
    bad_state.write_text("joint_angles: [0, 0]\n")
    with pytest.raises(aiauv.InputError) as raised:
        robot.mass_matrix(bad_state)
    assert raised.value.file == str(bad_state) and raised.value.key_path == "joint_angles"

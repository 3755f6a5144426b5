"""The robot model for model-based design (docs/python.md, "The robot model").

    robot = aiauv.Robot("configs/robots/eelume_paper.yaml")
    s = robot.state(joint_angles=[0.1] * 8, euler=[0, 0, 0.3], velocity=[0.2] + [0] * 13)
    M = robot.mass_matrix(s)               # (nv, nv), nv = 6 + joints
    zeta_dot = robot.forward_dynamics(s, u)  # u = [thrusts; joint torques]

A robot file is loaded by the project's loader and every term is computed by the functions
`aiauv-sim inspect` calls (the extension aiauv._core): the values are inspect's, to the bit.
"""
import os
from collections import namedtuple

import numpy as np

from . import _core

InputError = _core.InputError
NumericalError = _core.NumericalError

LinkPose = namedtuple("LinkPose", ["name", "position", "rotation", "euler"])
LinkPose.__doc__ = """One link frame in the inertial frame: position (3,) [m], rotation (3, 3)
(link frame to inertial frame), euler (3,) ZYX roll, pitch, yaw [rad] of the rotation."""

_STATE_KEYS = ("joint_angles", "position", "quaternion", "euler", "velocity")


def _vector(value):
    return None if value is None else np.asarray(value, dtype=np.float64).reshape(-1)


class Robot:
    """A robot file (docs/robot-format.md) as a model: M(q), the bias C(q,zeta) zeta, the drag
    D(q,zeta) zeta, the restoring g(q,R), B(q), forward dynamics, link poses and Jacobians.

    Every method takes a state: None (the rest pose: base at the origin, identity
    orientation, zero joint angles and velocity), a PlantState from `state()`, a dict with the
    keys of a state file (joint_angles, position, quaternion or euler, velocity; SI units), or
    the path of a state file. Vectors are in zeta order, zeta = [u v w p q r, joint rates]:
    nv = 6 + num_joints entries; the base twist is in the base link frame.

    Raises aiauv.InputError (a ValueError with file, key_path, line and reason) for a robot
    or state file the loader refuses."""

    def __init__(self, path):
        self.path = os.fspath(path)
        self._robot = _core.Robot(self.path)
        self.name = self._robot.name
        self.base_link = self._robot.base_link
        self.link_names = self._robot.link_names
        self.joint_names = self._robot.joint_names
        self.num_links = self._robot.num_links
        self.num_joints = self._robot.num_joints
        self.num_thrusters = self._robot.num_thrusters
        self.num_velocities = self._robot.num_velocities
        self.num_inputs = self._robot.num_inputs

    def __repr__(self):
        return (f"Robot({self.path!r}, name={self.name!r}, links={self.num_links}, "
                f"joints={self.num_joints}, thrusters={self.num_thrusters})")

    def state(self, joint_angles=None, position=None, quaternion=None, euler=None,
              velocity=None):
        """A PlantState: joint_angles (num_joints,) [rad], position (3,) [m] of the base link in
        the inertial frame, its orientation as a unit quaternion (4,) w x y z or ZYX Euler
        angles (3,) roll pitch yaw [rad] (not both), velocity zeta (nv,). Absent parts are zero
        (the identity orientation). A wrong length, a non-finite entry or a quaternion whose
        norm is not 1 within 1e-3 raises ValueError."""
        return self._robot.state(_vector(joint_angles), _vector(position), _vector(quaternion),
                                 _vector(euler), _vector(velocity))

    def load_state(self, path):
        """A state file (docs/robot-format.md, "State files") for this robot, as
        `aiauv-sim inspect --state` reads it."""
        return self._robot.load_state(os.fspath(path))

    def _state(self, state):
        if state is None:
            return self.state()
        if isinstance(state, _core.PlantState):
            return state
        if isinstance(state, (str, os.PathLike)):
            return self.load_state(state)
        if isinstance(state, dict):
            unknown = sorted(set(state) - set(_STATE_KEYS))
            if unknown:
                raise ValueError(f"unknown state keys {unknown}; expected {list(_STATE_KEYS)}")
            return self.state(**state)
        raise TypeError("a state is None, a PlantState, a dict of state-file keys or a path")

    def mass_matrix(self, state=None):
        """M(q) with added mass, (nv, nv), symmetric positive definite."""
        return self._robot.mass_matrix(self._state(state))

    def bias(self, state=None):
        """C(q, zeta) zeta, (nv,): the Coriolis and centripetal terms, added mass included."""
        return self._robot.bias(self._state(state))

    def drag(self, state=None):
        """D(q, zeta) zeta, (nv,): the hydrodynamic damping."""
        return self._robot.drag(self._state(state))

    def restoring(self, state=None):
        """g(q, R), (nv,): gravity and buoyancy."""
        return self._robot.restoring(self._state(state))

    def nonlinear(self, state=None):
        """n = C(q,zeta) zeta + D(q,zeta) zeta + g(q,R), (nv,)."""
        return self._robot.nonlinear(self._state(state))

    def actuation_matrix(self, state=None):
        """B(q) = [T(q) 0; T_q(q) I], (nv, num_thrusters + num_joints): tau = B u."""
        return self._robot.actuation_matrix(self._state(state))

    def forward_dynamics(self, state, u=None, tau=None):
        """zeta_dot (nv,) with M zeta_dot + n = B u, for inputs u = [thrusts [N]; joint torques
        [N m]] (num_inputs,), or for a generalized force tau (nv,) instead (not both; neither:
        u = 0). The plant's articulated-body algorithm; raises aiauv.NumericalError where it
        breaks down (a non-finite result)."""
        if u is not None and tau is not None:
            raise ValueError("give either u or tau, not both")
        s = self._state(state)
        if tau is not None:
            return self._robot.forward_dynamics_tau(s, _vector(tau))
        return self._robot.forward_dynamics(s, _vector(u))

    def link_poses(self, state=None):
        """[LinkPose(name, position (3,), rotation (3, 3), euler (3,))] of every link, in the
        robot file's link order, in the inertial frame."""
        poses = self._robot.link_poses(self._state(state))
        return [LinkPose(name, p, R, _core.Robot.euler_from_rotation(R))
                for name, (p, R) in zip(self.link_names, poses)]

    def link_index(self, link):
        """A link's index from its name (KeyError if none) or the index itself."""
        return self._robot.link_index(link)

    def link_jacobian(self, link, state=None, point=None):
        """The body Jacobian J (6, nv) of a link (name or index): nu = J zeta, nu = [v; w] the
        twist of the link frame, or of the frame at `point` (3,) [m, link frame] on the link,
        axes parallel to the link frame, expressed in it."""
        return self._robot.link_jacobian(self._state(state), self.link_index(link),
                                         _vector(point))


def load_robot(path):
    """Robot(path)."""
    return Robot(path)

# Initial state: a bent, moving robot, for tests and demos that should not start from the
# symmetric straight pose (where roll is not actuated). For the 9-link robots of
# configs/robots/ (8 joints). Format: docs/robot-format.md, "State files".
position: [1.0, -0.5, -2.0]        # base link origin, inertial frame (z up) [m]
euler: [0.1, -0.2, 0.3]            # roll, pitch, yaw of the base link [rad]
# Joints 1, 3, 5, 7 yaw (about z), joints 2, 4, 6, 8 pitch (about y) [rad].
joint_angles: [0.3, -0.2, 0.45, 0.1, -0.4, 0.25, -0.15, 0.5]
# zeta: base link twist in its own frame [u v w (m/s), p q r (rad/s)], then joint rates 1..8
# [rad/s].
velocity: [0.2, -0.05, 0.1, 0.05, -0.1, 0.15, 0.1, -0.2, 0.05, 0.15, -0.1, 0.2, -0.05, 0.1]

# Initial state: the outstretched robot at rest at the inertial origin, base link (link 1)
# frame aligned with the inertial frame (x forward, z up). For the 9-link robots of
# configs/robots/ (8 joints). Format: docs/robot-format.md, "State files".
position: [0.0, 0.0, 0.0]          # base link origin, inertial frame [m]
euler: [0.0, 0.0, 0.0]             # roll, pitch, yaw of the base link [rad]
joint_angles: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # joints 1..8 [rad]
# zeta = [u v w (m/s), p q r (rad/s) of the base link, body frame; joint rates 1..8 (rad/s)]
velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]

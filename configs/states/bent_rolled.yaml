# Initial state: a bent robot at rest, rolled and pitched, so that the restoring forces of a
# robot with its CB above its CG reach the joints too (`aiauv-sim inspect ROBOT --state` this
# file). For the 9-link robots of configs/robots/ (8 joints).
position: [0.0, 0.0, 0.0]
euler: [0.3, -0.15, 0.0]           # roll, pitch, yaw of the base link [rad]
# Joints 1, 3, 5, 7 yaw (about z), joints 2, 4, 6, 8 pitch (about y) [rad].
joint_angles: [0.3, -0.2, 0.45, 0.1, -0.4, 0.25, -0.15, 0.5]
velocity: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]

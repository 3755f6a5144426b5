# Initial state: the straight robot at rest, rolled by 0.2 rad (11.5 deg) about its axis, for
# looking at the restoring moments (`aiauv-sim inspect ROBOT --state` this file): with the CB
# a distance d above the CG in every link, g(q, R) has a roll moment of sum_i m_i g d sin(0.2)
# about the base link's x axis and nothing else. For the 9-link robots of configs/robots/.
position: [0.0, 0.0, 0.0]
euler: [0.2, 0.0, 0.0]             # roll, pitch, yaw of the base link [rad]
joint_angles: [0, 0, 0, 0, 0, 0, 0, 0]
velocity: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]

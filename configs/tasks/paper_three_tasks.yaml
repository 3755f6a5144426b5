# The case study's task stack (paper Section 5.2, eq. 34) for the 9-link Eelume robots.
#   task 1 (priority 1): position and ZYX orientation of the centre link (link5), position error
#                        in the centre link's frame, J_1 = [I 0] in centre-link coordinates
#   task 2 (priority 2): pitch and yaw of the front end (link9)
#   task 3 (priority 2): pitch and yaw of the back end (link1)
# Tasks 2 and 3 share a priority level and are projected by task 1's null space only (eq. 34);
# for these tasks that equals eq. 7 (they act on disjoint joints once the centre twist is fixed).
# Gains: Lambda_1 = diag(0.5, 0.5, 0.5, 0.1, 0.5, 0.5), Lambda_2 = Lambda_3 = 0.5 I (paper).
#
# The paper's set-points were "manually controlled" and are not given. This schedule moves the
# centre link's position (t = 10 s), then its pitch and yaw (t = 60 s), then the front and back
# ends' pitch and yaw (t = 110 s; until then they hold 0, so the centre's turn at 60 s shows
# the transient front/back deviations the paper describes), each through a third-order
# reference filter (omega = 0.3 rad/s, critically damped; the paper gives no frequency:
# docs/control.md, 'Set-points and reference filters'). Values: metres and radians, inertial
# frame (z up). The robot starts straight with link1 at the origin, so the centre link's origin
# starts at x = 1.41 m.
coordinate_link: link5
null_space: per_level
feedforward: false
tasks:
  - name: centre_pose
    type: link_pose
    link: link5
    position_frame: link
    orientation_jacobian: body_rates
    gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5]
    priority: 1
    setpoints:
      - {time_s: 0,  value: [1.41, 0.0, 0.0, 0.0, 0.0, 0.0]}
      - {time_s: 10, value: [3.41, 1.0, -1.0, 0.0, 0.0, 0.0]}
      - {time_s: 60, value: [3.41, 1.0, -1.0, 0.0, 0.2, 0.3]}
    filter: {natural_frequency_rad_s: 0.3, damping: 1.0}
  - name: front_orientation
    type: link_orientation
    link: link9
    components: [pitch, yaw]
    orientation_jacobian: body_rates
    gain: [0.5, 0.5]
    priority: 2
    setpoints:
      - {time_s: 0,   value: [0.0, 0.0]}
      - {time_s: 110, value: [-0.1, 0.6]}
    filter: {natural_frequency_rad_s: 0.3, damping: 1.0}
  - name: back_orientation
    type: link_orientation
    link: link1
    components: [pitch, yaw]
    orientation_jacobian: body_rates
    gain: [0.5, 0.5]
    priority: 2
    setpoints:
      - {time_s: 0,   value: [0.0, 0.0]}
      - {time_s: 110, value: [0.5, 0.0]}
    filter: {natural_frequency_rad_s: 0.3, damping: 1.0}

# Open-loop manoeuvre of the Table 1 AIAUV: both surge thrusters push for 10 s, then a yaw
# couple from the sway thrusters, then coast. No controller: thrusts go straight through
# saturation and the thruster map B(q).
name: open_loop_surge
description: Surge, turn and coast on the Table 1 robot, open loop
robot: robots/eelume_table1.yaml
duration_s: 30
integrator:
  method: rk4
  step_s: 1.0e-3
open_loop:
  interpolation: step
  # thrusters: 1 z (link3), 2 y (link3), 3 z (link5), 4 x, 5 x (link5), 6 y (link7), 7 z (link7)
  thrust_n:
    - {time_s: 0,  value: [0, 0, 0, 20, 20, 0, 0]}
    - {time_s: 10, value: [0, 10, 0, 20, 20, -10, 0]}
    - {time_s: 20, value: [0, 0, 0, 0, 0, 0, 0]}
output:
  path: results/open_loop_surge.h5
  rate_hz: 50

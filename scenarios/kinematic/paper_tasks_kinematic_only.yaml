# The case study's three tasks (configs/tasks/paper_three_tasks.yaml) in the kinematic-only
# mode: the robot's velocity is set to the SRMTP's zeta_r, i.e. perfect velocity tracking, the
# assumption of the kinematic literature that the paper argues against. It is the baseline the
# combined kinematic and dynamic controllers are compared with. Table 1 robot, straight at rest.
name: paper_tasks_kinematic_only
robot: robots/eelume_table1.yaml
controller: {type: kinematic_only}
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
integrator:
  method: rk4
  step_s: 1.0e-3   # no dynamics: the kinematic loop is slow (gains <= 0.5 1/s)
output:
  path: results/paper_tasks_kinematic_only.h5
  rate_hz: 20

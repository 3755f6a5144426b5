# The PD law with restoring compensation on the paper's Table 1 robot, its three tasks and their
# set-point schedule (scenarios/paper/fig2_smc.yaml with this law in place of the SMC; robots/
# and tasks/ come from the installation's share/aiauv/configs/). The last set-point change is at
# 110 s; by 160 s every task has converged. The library is the example's build, relative to
# this file.
name: paper_pd
robot: robots/eelume_table1.yaml
kinematic_control: tasks/paper_three_tasks.yaml
controller:
  type: plugin
  library: ../build/libpd_restoring_law.so
  gains:
    k_p: [2000, 2000, 2000, 500, 500, 500, 200, 200, 200, 200, 200, 200, 200, 200]
    k_i: [2000, 2000, 2000, 500, 500, 500, 200, 200, 200, 200, 200, 200, 200, 200]
  allocation: {mode: damped, damping: 0.02}
duration_s: 160
integrator: {method: rk4, step_s: 1.0e-3}
output: {path: paper_pd.h5, rate_hz: 10, links: false}

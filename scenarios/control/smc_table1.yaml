# The combined kinematic and dynamic controller (paper eq. 13) on the Table 1 robot: the case
# study's three tasks (configs/tasks/paper_three_tasks.yaml) and the first-order SMC with the
# paper's gains (configs/controllers/smc.yaml), thruster allocation with the damped inverse of
# eq. 32. Fixed-step RK4 at the paper's 1e-4 s (the SMC loop is stiff: docs/control.md, 'Time').
name: smc_table1
robot: robots/eelume_table1.yaml
controller: controllers/smc.yaml
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
integrator: {method: rk4, step_s: 1.0e-4}
output: {path: results/smc_table1.h5, rate_hz: 20}

# Paper Fig. 8: GSTA with adaptive gains on the Table 3 plant, Table 1 controller model.
# Same gains as Fig. 3.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: CVODE BDF (variable order and step, Newton with a dense difference-quotient
# Jacobian). The continuous velocity loop is stiff (fastest mode ~4200 1/s, control.md 5),
# which BDF handles; rtol 1e-6 / atol 1e-8 keeps the task errors within ~1e-4 of the RK4
# reference run (docs/paper-reproduction.md, 'Fast variants').
name: fig8_gsta_table3_fast
robot: robots/eelume_table3.yaml
controller_robot: robots/eelume_table1.yaml
controller: controllers/gsta.yaml
kinematic_control: tasks/paper_three_tasks.yaml
# The Table 3 robot is shorter: its centre link starts at x = 1.13 m with link1 at the origin;
# the base starts 0.28 m forward so that the centre link starts where it does on Table 1.
initial_state: {position: [0.28, 0, 0]}
duration_s: 160
integrator: {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
output: {path: results/paper/fig8_gsta_table3_fast.h5, rate_hz: 20}

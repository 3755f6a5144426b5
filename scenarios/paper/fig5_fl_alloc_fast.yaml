# Paper Fig. 5: feedback linearisation (eq. 37) with thruster allocation, Table 1 robot.
# k_p = 10; the commanded force goes through the damped inverse of eq. 32 and the 100 N saturation.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: CVODE BDF (variable order and step, Newton with a dense difference-quotient
# Jacobian). The continuous velocity loop is stiff (fastest mode ~4200 1/s, docs/control.md),
# which BDF handles; rtol 1e-6 / atol 1e-8 keeps the task errors within ~1e-4 of the RK4
# reference run (docs/paper-reproduction.md, 'Fast variants').
name: fig5_fl_alloc_fast
robot: robots/eelume_table1.yaml
controller: controllers/fl.yaml
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
# Stalled once 1000 steps average under 0.1 ms (docs/paper-reproduction.md, "Fast variants").
integrator: {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8, min_mean_step_s: 1.0e-4}
output: {path: results/paper/fig5_fl_alloc_fast.h5, rate_hz: 20}

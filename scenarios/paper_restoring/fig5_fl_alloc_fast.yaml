# Restoring set (scenarios/paper_restoring/, docs/paper-reproduction.md): fig5_fl_alloc_fast.yaml of
# scenarios/paper/ with the centre of buoyancy 6 cm above the centre of gravity in every
# link of the plant (the robot variant's restoring.cb_above_cg_m: the CG lowered, the inertia
# moved with it; docs/robot-format.md). Same gains, tasks and schedule as the nominal set.
# Plant and controller model alike carry the offset (the controller knows it).
# Paper Fig. 5: feedback linearisation (eq. 37) with thruster allocation, Table 1 robot.
# k_p = 10; the commanded force goes through the damped inverse of eq. 32 and the 100 N saturation.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: CVODE BDF (variable order and step, Newton with a dense difference-quotient
# Jacobian). The continuous velocity loop is stiff (fastest mode ~4200 1/s, docs/control.md),
# which BDF handles.
name: fig5_fl_alloc_fast
robot: {file: robots/eelume_table1.yaml, name: eelume_table1_cb6cm, restoring: {cb_above_cg_m: 0.06}}
controller: controllers/fl.yaml
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
# rtol 1e-7 / atol 1e-9 here, not the set's 1e-6 / 1e-8: at 1e-6 the roll transient after the
# 110 s step (the allocation cannot produce the roll moment) departs from the RK4 1e-4 reference
# by 1.3e-3 rad at 120.6 s; at 1e-7 by 2.3e-4 (docs/paper-reproduction.md, Fast variants).
# Stalled once 1000 steps average under 0.1 ms (docs/paper-reproduction.md, "Fast variants").
integrator: {method: cvode_bdf, rtol: 1.0e-7, atol: 1.0e-9, min_mean_step_s: 1.0e-4}
output: {path: results/paper_restoring/fig5_fl_alloc_fast.h5, rate_hz: 20}

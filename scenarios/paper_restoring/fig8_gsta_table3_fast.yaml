# Restoring set (scenarios/paper_restoring/, docs/paper-reproduction.md): fig8_gsta_table3_fast.yaml of
# scenarios/paper/ with the centre of buoyancy 6 cm above the centre of gravity in every
# link of the plant (the robot variant's restoring.cb_above_cg_m: the CG lowered, the inertia
# moved with it; docs/robot-format.md). Same gains, tasks and schedule as the nominal set.
# The controller's model keeps CG = CB, so its g_hat is zero and does not know the restoring
# moments (the paper's g_hat is an estimate): the SMC's boundary layer then leaves the
# pitch offset of Figs. 2/7 that the GSTA's integral action removes (Figs. 3/8).
# Paper Fig. 8: GSTA with adaptive gains on the Table 3 plant, Table 1 controller model.
# Same gains as Fig. 3.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: fixed-step RK4 at h = 5e-4 s (5x fewer steps than the paper's 1e-4 s), not
# CVODE. The GSTA's |s|^(1/2) sgn(s) and sgn(s) terms are not smooth at s = 0 and s sits there
# once sliding, so CVODE's error test and Newton iteration fail (its step collapses at once: "CVODE stalled").
# The regularised laws (controller.gains.sign: band or smooth) run under CVODE BDF but were
# measured either slower than this or further than 1e-4 from the reference, and a sampled GSTA
# needs >= 2 kHz (docs/performance.md, "The GSTA in fast mode"). At 5e-4 s the task errors stay
# within about 1e-4 of the 1e-4 s run; the thrusts' small chattering (~0.05 N) differs
# (docs/paper-reproduction.md, "Fast variants").
name: fig8_gsta_table3_fast
robot: {file: robots/eelume_table3.yaml, name: eelume_table3_cb6cm, restoring: {cb_above_cg_m: 0.06}}
controller_robot: robots/eelume_table1.yaml
controller: controllers/gsta.yaml
kinematic_control: tasks/paper_three_tasks.yaml
# The controller measures the base pose and the joint angles and computes the task values with
# its own (Table 1) kinematics, so it sees the centre link at x = 1.41 m (really 1.13 m on the
# shorter Table 3 robot) and the recorded /tasks/* values are the controller's.
duration_s: 160
integrator: {method: rk4, step_s: 5.0e-4}
output: {path: results/paper_restoring/fig8_gsta_table3_fast.h5, rate_hz: 20}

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
robot: robots/eelume_table3.yaml
controller_robot: robots/eelume_table1.yaml
controller: controllers/gsta.yaml
kinematic_control: tasks/paper_three_tasks.yaml
# The controller measures the base pose and the joint angles and computes the task values with
# its own (Table 1) kinematics, so it sees the centre link at x = 1.41 m (really 1.13 m on the
# shorter Table 3 robot) and the recorded /tasks/* values are the controller's.
duration_s: 160
integrator: {method: rk4, step_s: 5.0e-4}
output: {path: results/paper/fig8_gsta_table3_fast.h5, rate_hz: 20}

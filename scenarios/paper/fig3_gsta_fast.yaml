# Paper Fig. 3: GSTA with adaptive gains (eq. 27-29) on the Table 1 robot.
# Gains of Section 5.2.1 (configs/controllers/gsta.yaml); k1(0) = 0.4 (not given in the paper); allocation eq. 32.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: the sliding_mode integrator (docs/integrators.md) at h = 5e-3 s with G formed
# every 0.05 s, the exact law unchanged: its sgn(s) and |s|^(1/2) sgn(s) terms are stepped
# implicitly, so s slides at 0 exactly instead of chattering (RK4 needs 5e-4 s, and CVODE's
# error test fails at s = 0). Steps that start with some |s_i| above 3 alpha_m (reaching) are
# taken in 10 parts. Within 1e-4 of the RK4 1e-4 s run in the task errors over 160 s by the
# criterion of docs/performance.md ("The GSTA in fast mode"); the thrusts' small chattering
# differs (docs/paper-reproduction.md, "Fast variants").
name: fig3_gsta_fast
robot: robots/eelume_table1.yaml
controller: controllers/gsta.yaml
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
integrator: {method: sliding_mode, step_s: 5.0e-3, gain_interval_s: 0.05}
output: {path: results/paper/fig3_gsta_fast.h5, rate_hz: 20}

# Restoring set (scenarios/paper_restoring/, docs/paper-reproduction.md): fig2_smc_fast.yaml of
# scenarios/paper/ with the centre of buoyancy 6 cm above the centre of gravity in every
# link of the plant (the robot variant's restoring.cb_above_cg_m: the CG lowered, the inertia
# moved with it; docs/robot-format.md). Same gains, tasks and schedule as the nominal set.
# The controller's model keeps CG = CB, so its g_hat is zero and does not know the restoring
# moments (the paper's g_hat is an estimate): the SMC's boundary layer then leaves the
# pitch offset of Figs. 2/7 that the GSTA's integral action removes (Figs. 3/8).
# Paper Fig. 2: first-order SMC (eq. 20) on the Table 1 robot.
# Gains of Section 5.2.1 (configs/controllers/smc.yaml): K = 50/75, K_d = 30/45, boundary layer 0.07; allocation eq. 32.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: CVODE BDF (variable order and step, Newton with a dense difference-quotient
# Jacobian). The continuous velocity loop is stiff (fastest mode ~4200 1/s, docs/control.md),
# which BDF handles; rtol 1e-6 / atol 1e-8 keeps the task errors within ~1e-4 of the RK4
# reference run (docs/paper-reproduction.md, 'Fast variants').
name: fig2_smc_fast
robot: {file: robots/eelume_table1.yaml, name: eelume_table1_cb6cm, restoring: {cb_above_cg_m: 0.06}}
controller_robot: robots/eelume_table1.yaml   # CG = CB: the controller does not know the offset
controller: controllers/smc.yaml
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
# Stalled once 1000 steps average under 0.1 ms (docs/paper-reproduction.md, "Fast variants").
integrator: {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8, min_mean_step_s: 1.0e-4}
output: {path: results/paper_restoring/fig2_smc_fast.h5, rate_hz: 20}

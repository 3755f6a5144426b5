# Section 5.2.2 text: feedback linearisation, Table 3 plant, Table 1 model, k_p = 500.
# The paper needed k_p = 500 for all tasks to be fulfilled.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fast variant: CVODE BDF (variable order and step, Newton with a dense difference-quotient
# Jacobian). The continuous velocity loop is stiff (fastest mode ~4200 1/s, docs/control.md),
# which BDF handles; rtol 1e-6 / atol 1e-8 keeps the task errors within ~1e-4 of the RK4
# reference run (docs/paper-reproduction.md, 'Fast variants').
name: fl_table3_kp500_fast
robot: robots/eelume_table3.yaml
controller_robot: robots/eelume_table1.yaml
controller: {type: feedback_linearisation, gains: {k_p: 500}, allocation: {mode: ideal}}
kinematic_control: tasks/paper_three_tasks.yaml
# The controller measures the base pose and the joint angles and computes the task values with
# its own (Table 1) kinematics, so it sees the centre link at x = 1.41 m (really 1.13 m on the
# shorter Table 3 robot) and the recorded /tasks/* values are the controller's.
duration_s: 160
# Stalled once 1000 steps average under 0.1 ms (docs/paper-reproduction.md, "Fast variants").
integrator: {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8, min_mean_step_s: 1.0e-4}
output: {path: results/paper/fl_table3_kp500_fast.h5, rate_hz: 20}

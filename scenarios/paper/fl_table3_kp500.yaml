# Section 5.2.2 text: feedback linearisation, Table 3 plant, Table 1 model, k_p = 500.
# The paper needed k_p = 500 for all tasks to be fulfilled.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fixed-step RK4 at 1e-4 s, the paper's Simulink step; controller and filters at every stage.
name: fl_table3_kp500
robot: robots/eelume_table3.yaml
controller_robot: robots/eelume_table1.yaml
controller: {type: feedback_linearisation, gains: {k_p: 500}, allocation: {mode: ideal}}
kinematic_control: tasks/paper_three_tasks.yaml
# The Table 3 robot is shorter: its centre link starts at x = 1.13 m with link1 at the origin;
# the base starts 0.28 m forward so that the centre link starts where it does on Table 1.
initial_state: {position: [0.28, 0, 0]}
duration_s: 160
integrator: {method: rk4, step_s: 1.0e-4}
output: {path: results/paper/fl_table3_kp500.h5, rate_hz: 20}

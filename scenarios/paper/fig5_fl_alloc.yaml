# Paper Fig. 5: feedback linearisation (eq. 37) with thruster allocation, Table 1 robot.
# k_p = 10; the commanded force goes through the damped inverse of eq. 32 and the 100 N saturation.
# The case study of Section 5: tasks centre_pose (priority 1), front_orientation and
# back_orientation (priority 2, eq. 34) and their set-point schedule and reference filters
# in configs/tasks/paper_three_tasks.yaml; the last set-point change is at 110 s, the run
# ends 50 s later so that its final state shows whether the tasks are fulfilled.
# Fixed-step RK4 at 1e-4 s, the paper's Simulink step; controller and filters at every stage.
name: fig5_fl_alloc
robot: robots/eelume_table1.yaml
controller: controllers/fl.yaml
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
integrator: {method: rk4, step_s: 1.0e-4}
output: {path: results/paper/fig5_fl_alloc.h5, rate_hz: 20}

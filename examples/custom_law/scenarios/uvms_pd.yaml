# The PD law with restoring compensation on the BlueROV2 Heavy with a 6-joint arm
# (scenarios/vms/uvms_pid.yaml's robot and tasks, from the installation's share/aiauv/configs/),
# K_p and K_i of configs/controllers/uvms_pid.yaml; set-point step at 2 s, converged by 30 s.
name: uvms_pd
robot: robots/bluerov2_heavy_arm6.yaml
kinematic_control: tasks/uvms_arm6_tasks.yaml
controller:
  type: plugin
  library: ../build/libpd_restoring_law.so
  gains:
    k_p: [240.0, 250.0, 370.0, 5.5, 19.0, 22.0, 6.4, 4.2, 1.3, 0.017, 0.041, 0.0014]
    k_i: [590.0, 640.0, 920.0, 14.0, 48.0, 54.0, 16.0, 10.0, 3.4, 0.043, 0.1, 0.0034]
  allocation: {mode: variable, damping: 0.02, singular_threshold: 0.05}
initial_state: {joint_angles: [0.0, 0.6, -1.2, 0.0, 0.6, 0.0]}
duration_s: 30
integrator: {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
output: {path: uvms_pd.h5, rate_hz: 2, links: false}

# Paper Fig. 2 (scenarios/paper/fig2_smc_fast.yaml) with its velocity law written in Python:
# controller type python hands the gains below to the law's factory (smc_law.PythonSmc) when
# the scenario runs from Python, aiauv.run(this file, velocity_law=PythonSmc). The gains and the
# allocation are configs/controllers/smc.yaml's. aiauv-sim cannot run this scenario itself.
name: fig2_python_smc
robot: robots/eelume_table1.yaml
controller:
  type: python
  gains:
    k:   [50, 50, 50, 50, 50, 50, 75, 75, 75, 75, 75, 75, 75, 75]
    k_d: [30, 30, 30, 30, 30, 30, 45, 45, 45, 45, 45, 45, 45, 45]
    phi: 0.07
  allocation: {mode: damped, damping: 0.02}
kinematic_control: tasks/paper_three_tasks.yaml
duration_s: 160
integrator: {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
output: {path: results/python/fig2_python_smc.h5, rate_hz: 20}

# Robustness of the four velocity controllers on the same random robots: every link length
# +-20 %, the drag coefficients +-30 %, a CB-CG separation of up to 3 cm and a horizontal current
# of up to 0.1 m/s per axis, drawn for the plant only: the controllers keep the nominal Table 1
# model (controller_robot is pinned to it). Sample k is the same robot for every controller
# (draws depend on the seed, the sample number and the key, not on the controller).
# 4 controllers x 100 samples, 60 s each (the set-point steps at 10 s and 60 s of the case
# study's first task); --samples 10 for a quicker look (docs/sweeps.md).
#   build/aiauv-sim sweep scenarios/studies/robustness.yaml -o results/robustness
#   python3 scripts/plot_sweep.py box results/robustness/summary.csv --by set:controller
name: robustness
scenario: ../paper/fig2_smc_fast.yaml
set: {duration_s: 60, output.rate_hz: 10}
seed: 2026
samples: 100
axes:
  # Each controller with the integrator of its fast paper scenario: the adaptive GSTA's exact
  # law stops CVODE and runs on sliding_mode (docs/integrators.md; on the first 3 samples within
  # 2.0e-5 in the task errors of RK4 at 5e-4 s, 6.8x faster: docs/performance.md).
  - zip:
      - key: controller
        values: [controllers/smc.yaml, controllers/gsta.yaml, controllers/pid.yaml, controllers/fl.yaml]
      - key: integrator
        values:
          - {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
          - {method: sliding_mode, step_s: 5.0e-3, gain_interval_s: 0.05}
          - {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
          - {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
  - {key: 'links[*].length_m', target: plant, relative: true, uniform: [-0.2, 0.2]}
  - {key: hydrodynamics.drag_crossflow, target: plant, relative: true, uniform: [-0.3, 0.3]}
  - {key: hydrodynamics.drag_surge, target: plant, relative: true, uniform: [-0.3, 0.3]}
  - {key: hydrodynamics.drag_linear_crossflow, target: plant, relative: true, uniform: [-0.3, 0.3]}
  - {key: restoring.cb_above_cg_m, target: plant, uniform: [0.0, 0.03]}
  - {key: 'fluid.current_m_s[0]', target: plant, uniform: [-0.1, 0.1]}
  - {key: 'fluid.current_m_s[1]', target: plant, uniform: [-0.1, 0.1]}

# The four velocity controllers on robots heavier or lighter than their model: one weight error
# for the whole robot (common: every link's mass times the same factor, uniform in 0.98 ... 1.02,
# a trim error) at the nominal displaced volumes (fixed_volume), so the plant sinks or rises with
# a net force of (factor - 1) x 85.6 kg x g, up to 17 N, which the controllers' nominal model
# does not know. The factor of each case is the manifest's factor:robot.links[0].mass_kg column.
# Sample k is the same robot for every controller. 4 controllers x 20 samples, 30 s each (the
# set-point step at 10 s); --samples 3 for a quicker look (docs/sweeps.md).
#   build/aiauv-sim sweep scenarios/studies/weight_error.yaml -o results/weight_error
#   python3 scripts/plot_sweep.py box results/weight_error/summary.csv --by set:controller
name: weight_error
scenario: ../paper/fig2_smc_fast.yaml
set: {duration_s: 30, output.rate_hz: 10}
seed: 2026
samples: 20
axes:
  # Each controller with the integrator of its fast paper scenario (as in robustness.yaml).
  - zip:
      - key: controller
        values: [controllers/smc.yaml, controllers/gsta.yaml, controllers/pid.yaml, controllers/fl.yaml]
      - key: integrator
        values:
          - {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
          - {method: rk4, step_s: 5.0e-4}
          - {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
          - {method: cvode_bdf, rtol: 1.0e-6, atol: 1.0e-8}
  - {key: 'links[*].mass_kg', target: plant, relative: true, common: true, fixed_volume: true,
     uniform: [-0.02, 0.02]}

# A gain grid of the first-order SMC (paper eq. 20) on the case study: the gain K scaled by
# 0.5 ... 2 (every component; relative: K = K_paper * (1 + x)) against the boundary layer phi.
# 30 s with the fast integrator (the set-point step of the centre link at t = 10 s), 16 cases.
#   build/aiauv-sim sweep scenarios/studies/smc_gain_grid.yaml -o results/smc_gain_grid
#   python3 scripts/plot_sweep.py heatmap results/smc_gain_grid/summary.csv \
#     --x set:controller.gains.phi --y set:controller.gains.k --z centre_pose.position.final_error
name: smc_gain_grid
scenario: ../paper/fig2_smc_fast.yaml
set: {duration_s: 30, output.rate_hz: 10}
axes:
  - {key: controller.gains.k, relative: true, values: [-0.5, 0.0, 0.5, 1.0]}
  - {key: controller.gains.phi, values: [0.01, 0.03, 0.07, 0.15]}

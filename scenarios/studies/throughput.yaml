# The throughput benchmark of docs/sweeps.md: 20 short SMC runs (60 s of the case study, fast
# integrator), phi from 0.03 to 0.12.
#   build/aiauv-sim sweep scenarios/studies/throughput.yaml -o /tmp/tp1 --jobs 1
name: throughput
scenario: ../paper/fig2_smc_fast.yaml
set: {duration_s: 60, output.rate_hz: 10}
axes:
  - {key: controller.gains.phi, linspace: [0.03, 0.12, 20]}

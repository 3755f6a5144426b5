# Generalized super-twisting algorithm with adaptive gains, eqs. 27-28 and 35, with the paper's
# gains (Section 5.2.1): beta = 80, epsilon = 1e-5, lambda = [0.1 e6, 10 e8], gamma1 = omega1 = 1,
# alpha_m = [0.005 e6, 5e-5 e8]. k2 is algebraic (eq. 29b's dot is a misprint: docs/control.md,
# 'Adaptive GSTA').
# k1(0) is not given in the paper: 0.4 makes the linear part k1 beta comparable to the SMC's K_d.
# sign: exact (the default, the paper's law; RK4 only). A regularised law for CVODE BDF is
# sign: band or smooth with sign_band: delta per component (<= 0.1 alpha_m), e.g.
# [5e-6 e6, 5e-8 e8]; docs/scenario.md and docs/performance.md (speed, accuracy, why not the default).
type: gsta
gains:
  beta: 80
  epsilon: 1.0e-5
  lambda:  [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 10, 10, 10, 10, 10, 10, 10, 10]
  gamma1: 1
  omega1: 1
  alpha_m: [0.005, 0.005, 0.005, 0.005, 0.005, 0.005, 5.0e-5, 5.0e-5, 5.0e-5, 5.0e-5, 5.0e-5, 5.0e-5, 5.0e-5, 5.0e-5]
  k1_0: 0.4
allocation: {mode: damped, damping: 0.02}

# First-order sliding mode controller, eq. 20, with the paper's gains (Section 5.2.1):
# K = diag(50 e6, 75 e8), K_d = diag(30 e6, 45 e8), boundary layer phi = 0.07 e14 (the sgn of
# eq. 20 replaced by sat(s/phi)). Order of the 14 components: base u v w p q r, joints 1-8.
type: smc
gains:
  k:   [50, 50, 50, 50, 50, 50, 75, 75, 75, 75, 75, 75, 75, 75]
  k_d: [30, 30, 30, 30, 30, 30, 45, 45, 45, 45, 45, 45, 45, 45]
  phi: 0.07
  ideal_sign: false
allocation: {mode: damped, damping: 0.02}   # T^+ = T^T (T T^T + 0.02 I)^-1, eq. 32

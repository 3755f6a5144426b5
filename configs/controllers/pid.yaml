# PID velocity controller, eq. 36, with the paper's gains (Section 5.2.1): k_p = 250, k_d = 80
# (a reference-acceleration feed-forward on zeta_r_dot), k_i = 10.
type: pid
gains: {k_p: 250, k_i: 10, k_d: 80}
allocation: {mode: damped, damping: 0.02}

# Feedback linearisation, eq. 37, with the paper's gain for the Table 1 robot: k_p = 10
# (Section 5.2.1). The paper's Fig. 6 runs it without allocation: override with
# allocation.mode = ideal (or use fl_ideal.yaml).
type: feedback_linearisation
gains: {k_p: 10}
allocation: {mode: damped, damping: 0.02}

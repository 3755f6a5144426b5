# Feedback linearisation without thruster allocation (paper Fig. 6): the commanded generalized
# force is applied to the plant directly ("ideal actuation"), k_p = 10 as in Section 5.2.1.
type: feedback_linearisation
gains: {k_p: 10}
allocation: {mode: ideal}

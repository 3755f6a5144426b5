# Feedback linearisation on the Table 3 plant with the Table 1 controller model (Section 5.2.2):
# the paper needed k_p = 200 to get stable results (and k_p = 500 to fulfil all tasks); ideal
# actuation (no allocation), as in its Fig. 9.
type: feedback_linearisation
gains: {k_p: 200}
allocation: {mode: ideal}

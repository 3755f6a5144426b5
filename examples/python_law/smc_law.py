"""The paper's first-order sliding-mode law (eq. 20) written in Python, for aiauv.run:

    tau = g_hat - K_d s - K sat(s / phi)

with the operations in the order the built-in law (src/control/velocity_controllers.cpp)
performs them, so that both give the same numbers (docs/python.md, "Velocity laws in Python").
"""
import numpy as np

import aiauv


class PythonSmc(aiauv.VelocityLaw):
    """SMC with a boundary layer; gains k, k_d (N values or one) and phi (one or N)."""

    name = "python_smc"
    needs = ("restoring_term",)
    default_restoring_scale = 1.0  # eq. 20 has the g_hat term

    def __init__(self, dim, gains):
        self.dim = dim
        self.k = np.broadcast_to(np.asarray(gains["k"], dtype=float), (dim,)).copy()
        self.k_d = np.broadcast_to(np.asarray(gains["k_d"], dtype=float), (dim,)).copy()
        self.phi = np.broadcast_to(np.asarray(gains["phi"], dtype=float), (dim,)).copy()
        if (self.k <= 0).any() or (self.k_d < 0).any() or (self.phi <= 0).any():
            raise ValueError("PythonSmc: k and phi must be positive, k_d non-negative")
        self._switch = np.empty(dim)

    def evaluate(self, inputs, state, tau, state_dot):
        s = inputs.s
        np.clip(s / self.phi, -1.0, 1.0, out=self._switch)
        tau[:] = inputs.g_hat - self.k_d * s - self.k * self._switch

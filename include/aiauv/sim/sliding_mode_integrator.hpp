#pragma once
// A fixed-step integrator for closed loops with the adaptive GSTA (eqs. 27-28, 35, sign: exact):
// the law's set-valued and non-Lipschitz terms are stepped implicitly (Moreau-type), the smooth
// rest of the closed loop by the explicit trapezoidal rule, so the sliding motion is integrated
// instead of the chattering around it (docs/integrators.md).
//
// Per step h from (t, x): one right-hand side at x and one at a prediction of the step's end
// (Adams-Bashforth for the configuration and filters, from the last steps) give the plant's
// drift without the law, a = zeta_dot - G tau_law, at both ends and zeta_r at the end
// (G = d zeta_dot / d tau = M^-1 B S A from the plant's mass matrix, thruster map and
// saturation and the allocation's linear map, formed every gain_interval_s). The
// step's s_+ solves the generalised equation (set_valued_step.hpp)
//     s_+ = zeta - zeta_r+ + h/2 (a + a~) + h/2 G (tau_law + tau_law,+),
//     z_+ = z - h/2 k2 psi(s) - h/2 k2 psi(s_+) - h k2 Sgn(s_+) / 2,
// the trapezoidal rule on everything but sgn, which is implicit Euler (exact while sgn holds
// its value, and s stays exactly 0 while a component slides). The configuration and the
// filter states follow the trapezoidal rule with zeta_+. k1 grows at its rate over the part of
// the step in which |s_i| > alpha_m on the line from s to s_+ (the switch is located, not
// sampled). While s is far outside the adaptation's dead band (reaching) a step is taken in
// equal parts. With any other law (or none) it is the explicit trapezoidal rule (Heun).
#include <memory>

#include "aiauv/sim/integrator.hpp"

namespace aiauv {

class ClosedLoop;

struct SlidingModeSettings {
  double step_s = 2.5e-3;
  /// How often G = M^-1 B S A is formed again (a CRBA and a Cholesky factor, no right-hand
  /// side) [s].
  double gain_interval_s = 0.1;
  double newton_tolerance = 1e-12;  ///< on the step equation's residual [m/s, rad/s]
  int max_newton_iterations = 30;
  /// Reaching: a step that starts with max_i |s_i| / alpha_m,i above this ratio is taken in
  /// reaching_substeps equal parts (the reaching transient is faster than step_s resolves);
  /// 0 never divides.
  double reaching_ratio = 3.0;
  int reaching_substeps = 10;
};

/// loop may be null (then, or for a law other than the exact GSTA, the method is Heun's). The
/// loop must outlive the integrator, and rhs must be loop.rhs.
std::unique_ptr<Integrator> makeSlidingModeIntegrator(OdeRhs rhs, int size,
                                                      const SlidingModeSettings& settings,
                                                      ClosedLoop* loop);

}  // namespace aiauv

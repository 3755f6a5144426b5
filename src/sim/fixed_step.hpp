#pragma once
// The fixed-step integrators' advance (RK4, sliding_mode): from t0 to t_end by steps of h.
#include <algorithm>
#include <cmath>

#include "aiauv/sim/integrator.hpp"

namespace aiauv::sim_detail {

/// step(t, dt) at t = t0 + k h exactly (counted from t0: no drift from repeated addition), the
/// last step shortened when t_end is off the grid. interrupted() is polled every 256 steps
/// (cheap, and a long segment still reacts to Ctrl-C within milliseconds); when it returns true
/// the advance throws IntegrationInterrupted.
template <class Step, class Interrupted>
void advanceFixedSteps(double t0, double t_end, double h, Step&& step, Interrupted&& interrupted) {
  const long n_full = static_cast<long>(std::floor((t_end - t0) / h * (1.0 + 1e-12)));
  for (long k = 0; k < n_full; ++k) {
    if ((k & 255) == 255 && interrupted()) throw IntegrationInterrupted();
    step(t0 + static_cast<double>(k) * h, h);
  }
  const double t_grid = t0 + static_cast<double>(n_full) * h;
  const double rest = t_end - t_grid;
  if (rest > 1e-12 * std::max(1.0, std::abs(t_end))) step(t_grid, rest);
}

}  // namespace aiauv::sim_detail

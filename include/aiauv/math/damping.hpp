#pragma once
// The variable damping of a damped least-squares inverse A^T (A A^T + lambda^2 I)^-1
// (Nakamura & Hanafusa 1986, Chiaverini 1997; docs/control.md). With sigma the smallest
// singular value of A, eps > 0 the threshold and lambda_max the largest damping factor,
//
//   lambda^2(sigma) = (1 - (sigma/eps)^2) lambda_max^2   for sigma < eps,
//   lambda^2(sigma) = 0                                  for sigma >= eps,
//
// so A is inverted exactly while it is well conditioned, and lambda^2 grows continuously (with a
// kink at eps) to lambda_max^2 as A loses rank. The SRMTP's task inverses configure lambda_max
// (damping_max), the thruster allocation of eq. 32 configures lambda_max^2 itself (its q of
// Q = q I_6): both go through dampingFraction, the one place where the law is written.
//
// Names: "damping factor" is lambda, "damping squared" is lambda^2, the term added to the Gram
// matrix's diagonal. Inline: these run inside the hot paths' loops.

namespace aiauv {

/// lambda^2 / lambda_max^2 = 1 - (sigma_min / threshold)^2 below the threshold, 0 at and above it
/// (and for a NaN sigma_min). In [0, 1] for sigma_min >= 0 and threshold > 0.
inline double dampingFraction(double sigma_min, double threshold) {
  if (!(sigma_min < threshold)) return 0.0;
  const double ratio = sigma_min / threshold;
  return 1.0 - ratio * ratio;
}

/// lambda^2 for the largest damping factor lambda_max (not squared).
inline double dampingSquared(double sigma_min, double threshold, double lambda_max) {
  return dampingFraction(sigma_min, threshold) * lambda_max * lambda_max;
}

/// The right derivative d/dt dampingFraction(sigma_min(t), threshold) given the rate of
/// sigma_min^2 (the smallest eigenvalue of A A^T, which is smooth where sigma_min is not):
/// -rate / threshold^2 below the threshold, and at it when sigma_min is falling (the damping
/// switches on), 0 otherwise. The kink at the threshold gives the one-sided rate that the
/// motion goes on to see.
inline double dampingFractionRate(double sigma_min, double sigma_min_squared_rate,
                                  double threshold) {
  const bool active =
      sigma_min < threshold || (sigma_min == threshold && sigma_min_squared_rate < 0.0);
  return active ? -sigma_min_squared_rate / (threshold * threshold) : 0.0;
}

}  // namespace aiauv

#pragma once
// sin and cos of one angle together, inline, for the joints' plane rotations (updateKinematics):
// glibc's sincos is a call of ~110 instructions per joint. Cody-Waite reduction by pi/2 (two
// parts of pi/2, 33 + 53 bits) and the Taylor series of both on |r| <= pi/4 (the terms left
// out are below 2e-19 relative). Within one ulp of std::sin / std::cos on |x| <= 1e4, except
// near the nonzero multiples k pi/2, where the result is tiny and the 53-bit second part of
// pi/2 (off by <= 6.5e-27, times |k| <= 6367) shows in its last bits: there the error is below
// 1e-22 in absolute terms (sin(pi) = 1.2e-16 is hundreds of thousands of its ulps off), which
// no rotation can tell. tests/math/test_sincos.cpp measures both. Outside |x| <= kSinCosInlineMaxRad (and for NaN
// and infinities) it is std::sin / std::cos. sin(-0) is +0.
#include <cmath>

// The reduction's k = round(x 2/pi) needs IEEE evaluation of (x 2/pi + 1.5 2^52) - 1.5 2^52:
// -ffast-math (-fassociative-math) folds it to x 2/pi and breaks every angle.
#if defined(__FAST_MATH__)
#define AIAUV_SINCOS_STD_ONLY 1
#endif

namespace aiauv {

inline constexpr double kSinCosInlineMaxRad = 1.0e4;

inline void sinCos(double x, double& sin_x, double& cos_x) {
#ifdef AIAUV_SINCOS_STD_ONLY
  sin_x = std::sin(x);
  cos_x = std::cos(x);
  return;
#endif
  if (!(std::abs(x) <= kSinCosInlineMaxRad)) {
    sin_x = std::sin(x);
    cos_x = std::cos(x);
    return;
  }
  // k = round(x / (pi/2)) by the 1.5 * 2^52 shift (exact for |k| < 2^51, in any rounding of
  // the product); pi/2 = kPio2Hi + kPio2Lo with kPio2Hi of 33 significant bits, so k kPio2Hi is
  // exact for |k| < 2^20 and x - k kPio2Hi is exact (Sterbenz).
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kShift = 6755399441055744.0;         // 1.5 * 2^52
  constexpr double kPio2Hi = 1.57079632673412561417;     // pi/2 to 33 bits
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  const double k = (x * kTwoOverPi + kShift) - kShift;
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double r2 = r * r;
  // sin r = r + r^3 (-1/3! + r^2 (1/5! - ...)) to r^17, cos r = 1 - r^2/2 + r^4 (1/4! - ...)
  // to r^18.
  const double ps =
      -1.0 / 6.0 +
      r2 * (1.0 / 120.0 +
            r2 * (-1.0 / 5040.0 +
                  r2 * (1.0 / 362880.0 +
                        r2 * (-1.0 / 39916800.0 +
                              r2 * (1.0 / 6227020800.0 +
                                    r2 * (-1.0 / 1307674368000.0 +
                                          r2 * (1.0 / 355687428096000.0)))))));
  const double pc =
      1.0 / 24.0 +
      r2 * (-1.0 / 720.0 +
            r2 * (1.0 / 40320.0 +
                  r2 * (-1.0 / 3628800.0 +
                        r2 * (1.0 / 479001600.0 +
                              r2 * (-1.0 / 87178291200.0 +
                                    r2 * (1.0 / 20922789888000.0 +
                                          r2 * (-1.0 / 6402373705728000.0)))))));
  const double s = r + r * r2 * ps;
  // 1 - r^2/2 with its rounding error recovered (w is exact to a half ulp; (1 - w) - h is the
  // part of h that w lost): cos to under an ulp where 1 - r^2/2 alone loses one.
  const double h = 0.5 * r2, w = 1.0 - h;
  const double c = w + (((1.0 - w) - h) + r2 * r2 * pc);
  switch (static_cast<long long>(k) & 3) {
    case 0:
      sin_x = s;
      cos_x = c;
      break;
    case 1:
      sin_x = c;
      cos_x = -s;
      break;
    case 2:
      sin_x = -s;
      cos_x = -c;
      break;
    default:
      sin_x = -c;
      cos_x = s;
      break;
  }
}

}  // namespace aiauv

#pragma once
// Deterministic elementary functions for the sea state.
//
// The realisation (frequencies, wave numbers, amplitudes, phases) and the per-step kinematics must
// re-simulate bit-identically from a recording on any machine. The C library's exp, log, sin, cos
// and tanh are only "faithful" (within an ulp or so) and differ between libm versions and
// vendors, so the waves code does not use them: these functions are built from IEEE-754 +, -, *,
// / and sqrt alone (range reduction and fixed polynomials), and the waves sources are compiled with
// -ffp-contract=off. Same source and compiler settings then give the same bits everywhere.
//
// Accuracy (checked in det_math_test against libm): exp, log, sin, cos within 2 ulp, expm1 and
// tanh within 3, on the stated domains. The vector kernels used by the kinematics
// (src/waves/wave_simd.h) are the same arithmetic lane by lane, so scalar and vector results are
// identical.

#include <cstdint>

namespace liftsim {

inline constexpr double kPi = 3.141592653589793;
inline constexpr double kTwoPi = 6.283185307179586;

// e^x. Returns 0 for x < -708 (the subnormal range is flushed) and +inf for x > 709.78.
double DetExp(double x) noexcept;
// e^x - 1, accurate for small |x|.
double DetExpm1(double x) noexcept;
// Natural logarithm; -inf at 0, NaN for x < 0.
double DetLog(double x) noexcept;
// x^y for x > 0 as e^(y ln x); 0 for x == 0 and y > 0; NaN for x < 0.
double DetPow(double x, double y) noexcept;
// x^n for an integer n (repeated squaring; exact order of operations).
double DetPowInt(double x, int n) noexcept;
// sin and cos; accurate for |x| < 2.1e8 (deterministic but less accurate beyond).
void DetSinCos(double x, double* sin_x, double* cos_x) noexcept;
double DetSin(double x) noexcept;
double DetCos(double x) noexcept;
double DetTanh(double x) noexcept;
// ln Gamma(x) for x > 0 (Stirling series after shifting x above 15).
double DetLogGamma(double x) noexcept;

}  // namespace liftsim

#pragma once
// Internal to the waves sources: four-lane double vectors (GCC/Clang vector extensions) and the
// deterministic kernels built on them. Every operation is an IEEE-754 +, -, *, / or a bit
// operation, so a lane computes exactly what the scalar code would; the waves sources are compiled
// with -ffp-contract=off so no multiply-add is fused differently in one build than in another.
//
// Vectors are passed by reference (not by value) so that no function has a 32-byte vector in its
// ABI (which would differ between SSE2 and AVX builds); the helpers are always inlined anyway.

#include <cstdint>
#include <cstring>

namespace liftsim::wave_simd {

using V4 = double __attribute__((vector_size(32)));
using U4 = std::uint64_t __attribute__((vector_size(32)));
inline constexpr int kLanes = 4;

[[gnu::always_inline]] inline void Load(const double* p, V4* v) {
  std::memcpy(v, p, sizeof(V4));
}
[[gnu::always_inline]] inline void Store(const V4& v, double* p) {
  std::memcpy(p, &v, sizeof(V4));
}

// Lane-wise select: where `mask` is all ones take a, else b.
[[gnu::always_inline]] inline void Select(const U4& mask, const V4& a, const V4& b, V4* out) {
  *out = (V4)(((U4)a & mask) | ((U4)b & ~mask));
}

// Lane-wise clamp to [lo, hi]; NaN stays NaN.
[[gnu::always_inline]] inline void Clamp(const V4& x, double lo, double hi, V4* out) {
  const V4 vlo = {lo, lo, lo, lo};
  const V4 vhi = {hi, hi, hi, hi};
  V4 y;
  Select((U4)(x < lo), vlo, x, &y);
  Select((U4)(y > hi), vhi, y, out);
}

// Fixed-order horizontal sum: (l0 + l1) + (l2 + l3).
[[gnu::always_inline]] inline double Sum(const V4& v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// Round-to-nearest by the 1.5 * 2^52 trick: for |y| < 2^51, (y + M) - M is y rounded to an
// integer, and the low mantissa bits of (y + M) hold that integer in two's complement.
inline constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52

// pi/2 = kPio2_1 + kPio2_2 + kPio2_3 (Cody-Waite): the first two have 26 significant bits, so
// n * kPio2_1 and n * kPio2_2 are exact for |n| < 2^27 (|x| < 2.1e8).
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
inline constexpr double kPio2_1 = 0x1.921fb5p+0;
inline constexpr double kPio2_2 = 0x1.110b46p-26;
inline constexpr double kPio2_3 = 0x1.1a62633145c07p-54;

// ln 2 = kLn2Hi + kLn2Lo; kLn2Hi has 32 significant bits (n * kLn2Hi exact for |n| < 2^21).
inline constexpr double kInvLn2 = 0x1.71547652b82fep+0;
inline constexpr double kLn2Hi = 0x1.62e42feep-1;
inline constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;

// sin and cos on the reduced argument |r| <= pi/4 (+ rounding) by their Taylor series, cut where
// the next term is below 1e-18 of the result: sin to r^17, cos to r^16.
[[gnu::always_inline]] inline void SinCosReduced(const V4& r, V4* s, V4* c) {
  const V4 r2 = r * r;
  V4 ps = r2 * (1.0 / 355687428096000.0) - 1.0 / 1307674368000.0;  // 1/17!, 1/15!
  ps = ps * r2 + 1.0 / 6227020800.0;                               // 1/13!
  ps = ps * r2 - 1.0 / 39916800.0;                                 // 1/11!
  ps = ps * r2 + 1.0 / 362880.0;                                   // 1/9!
  ps = ps * r2 - 1.0 / 5040.0;                                     // 1/7!
  ps = ps * r2 + 1.0 / 120.0;                                      // 1/5!
  ps = ps * r2 - 1.0 / 6.0;                                        // 1/3!
  *s = r + (r * r2) * ps;
  V4 pc = r2 * (1.0 / 20922789888000.0) - 1.0 / 87178291200.0;  // 1/16!, 1/14!
  pc = pc * r2 + 1.0 / 479001600.0;                             // 1/12!
  pc = pc * r2 - 1.0 / 3628800.0;                               // 1/10!
  pc = pc * r2 + 1.0 / 40320.0;                                 // 1/8!
  pc = pc * r2 - 1.0 / 720.0;                                   // 1/6!
  pc = pc * r2 + 1.0 / 24.0;                                    // 1/4!
  pc = pc * r2 - 0.5;                                           // 1/2!
  *c = 1.0 + r2 * pc;
}

// sin(x), cos(x): x = n pi/2 + r, then the quadrant n mod 4 swaps and negates:
//   n = 0: ( sin r,  cos r)   n = 1: ( cos r, -sin r)
//   n = 2: (-sin r, -cos r)   n = 3: (-cos r,  sin r)
// Accurate (about 1 ulp) for |x| < 2.1e8; beyond, deterministic but less accurate.
[[gnu::always_inline]] inline void SinCos(const V4& x, V4* sin_x, V4* cos_x) {
  const V4 t = x * kTwoOverPi + kRoundMagic;
  const V4 n = t - kRoundMagic;
  const U4 q = (U4)t;
  V4 r = x - n * kPio2_1;
  r = r - n * kPio2_2;
  r = r - n * kPio2_3;
  V4 s;
  V4 c;
  SinCosReduced(r, &s, &c);
  const U4 odd = -(q & 1u);
  V4 sq;
  V4 cq;
  Select(odd, c, s, &sq);
  Select(odd, s, c, &cq);
  *sin_x = (V4)((U4)sq ^ ((q & 2u) << 62));
  *cos_x = (V4)((U4)cq ^ (((q + 1u) & 2u) << 62));
}

// exp(x) = 2^n e^r, x = n ln 2 + r, |r| <= ln(2)/2, e^r by its Taylor series to r^13. The
// argument is clamped to [-708, 709] (results stay normal and finite); callers that need the
// true limits (0 and +inf beyond) handle them outside.
[[gnu::always_inline]] inline void Exp(const V4& x_in, V4* out) {
  V4 x;
  Clamp(x_in, -708.0, 709.0, &x);
  const V4 t = x * kInvLn2 + kRoundMagic;
  const V4 n = t - kRoundMagic;
  V4 r = x - n * kLn2Hi;
  r = r - n * kLn2Lo;
  V4 p = r * (1.0 / 6227020800.0) + 1.0 / 479001600.0;  // 1/13!, 1/12!
  p = p * r + 1.0 / 39916800.0;                         // 1/11!
  p = p * r + 1.0 / 3628800.0;                          // 1/10!
  p = p * r + 1.0 / 362880.0;                           // 1/9!
  p = p * r + 1.0 / 40320.0;                            // 1/8!
  p = p * r + 1.0 / 5040.0;                             // 1/7!
  p = p * r + 1.0 / 720.0;                              // 1/6!
  p = p * r + 1.0 / 120.0;                              // 1/5!
  p = p * r + 1.0 / 24.0;                               // 1/4!
  p = p * r + 1.0 / 6.0;                                // 1/3!
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // 2^n: n + 1023 lies in [2, 2046]; it sits in the low mantissa bits of (n + 1023 + M).
  const U4 biased = (U4)(n + (kRoundMagic + 1023.0));
  *out = p * (V4)(biased << 52);
}

}  // namespace liftsim::wave_simd

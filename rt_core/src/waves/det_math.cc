#include "liftsim/rt_core/waves/det_math.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "wave_simd.h"

namespace liftsim {
namespace {

using wave_simd::V4;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 1/n! for n <= 18 (n! is an exact double up to 18!, so each is one correctly rounded division).
constexpr double InvFactorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i)
    f *= i;
  return 1.0 / f;
}

}  // namespace

double DetExp(double x) noexcept {
  if (x != x) return x;
  if (x < -708.0) return 0.0;
  if (x > 709.782712893384) return kInf;
  const V4 v = {x, x, x, x};
  V4 e;
  wave_simd::Exp(v, &e);
  return e[0];
}

// |x| < 0.7: Taylor series to x^18 (next term below 1e-20 relative); else e^x - 1, where the
// subtraction loses at most a factor e^0.7 / (e^0.7 - 1) = 2 of relative accuracy.
double DetExpm1(double x) noexcept {
  if (x != x) return x;
  if (std::fabs(x) < 0.7) {
    double p = InvFactorial(18);
    for (int n = 17; n >= 1; --n)
      p = p * x + InvFactorial(n);
    return p * x;
  }
  if (x < -708.0) return -1.0;
  return DetExp(x) - 1.0;
}

// x = 2^e m with m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.1716, by its series 2 (s + s^3/3 + ... + s^23/23) (next term below 1e-19).
double DetLog(double x) noexcept {
  if (x != x) return x;
  if (x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  if (x == kInf) return kInf;
  int e = 0;
  if (x < 0x1p-1022) {  // subnormal: scale into the normal range
    x *= 0x1p54;
    e = -54;
  }
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  e += static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  if (m > 1.4142135623730951) {
    m *= 0.5;
    e += 1;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double p = 1.0 / 23.0;
  for (int k = 21; k >= 1; k -= 2)
    p = p * s2 + 1.0 / k;
  const double ln_m = 2.0 * s * p;
  const double de = static_cast<double>(e);
  return de * wave_simd::kLn2Hi + (ln_m + de * wave_simd::kLn2Lo);
}

double DetPow(double x, double y) noexcept {
  if (x == 0.0) return y > 0.0 ? 0.0 : (y == 0.0 ? 1.0 : kInf);
  if (!(x > 0.0)) return kNaN;
  if (y == 0.0) return 1.0;
  return DetExp(y * DetLog(x));
}

double DetPowInt(double x, int n) noexcept {
  if (n < 0) return 1.0 / DetPowInt(x, -n);
  double result = 1.0;
  double base = x;
  unsigned u = static_cast<unsigned>(n);
  while (u != 0) {
    if (u & 1u) result *= base;
    u >>= 1;
    if (u != 0) base *= base;
  }
  return result;
}

void DetSinCos(double x, double* sin_x, double* cos_x) noexcept {
  const V4 v = {x, x, x, x};
  V4 s;
  V4 c;
  wave_simd::SinCos(v, &s, &c);
  *sin_x = s[0];
  *cos_x = c[0];
}

double DetSin(double x) noexcept {
  double s = 0.0;
  double c = 0.0;
  DetSinCos(x, &s, &c);
  return s;
}

double DetCos(double x) noexcept {
  double s = 0.0;
  double c = 0.0;
  DetSinCos(x, &s, &c);
  return c;
}

// tanh|x| = -expm1(-2|x|) / (2 + expm1(-2|x|)), no cancellation at small |x|; 1 beyond 22.
double DetTanh(double x) noexcept {
  if (x != x) return x;
  const double ax = std::fabs(x);
  double t = 1.0;
  if (ax < 22.0) {
    const double em = DetExpm1(-2.0 * ax);
    t = -em / (2.0 + em);
  }
  return x < 0.0 ? -t : t;
}

// ln Gamma(x) = ln Gamma(x + m) - ln(x (x+1) ... (x+m-1)) with x + m >= 15, then Stirling:
// ln Gamma(z) = (z - 1/2) ln z - z + ln(2 pi)/2 + sum B_2k / (2k (2k-1) z^(2k-1)), to k = 6
// (next term below 1e-16 of the result at z = 15).
double DetLogGamma(double x) noexcept {
  if (!(x > 0.0)) return kNaN;
  if (x == kInf) return kInf;
  double shift_log = 0.0;
  double z = x;
  double prod = 1.0;
  while (z < 15.0) {
    prod *= z;
    z += 1.0;
    if (prod > 1e280) {
      shift_log += DetLog(prod);
      prod = 1.0;
    }
  }
  shift_log += DetLog(prod);
  const double iz = 1.0 / z;
  const double iz2 = iz * iz;
  double series = -691.0 / 360360.0;
  series = series * iz2 + 1.0 / 1188.0;
  series = series * iz2 - 1.0 / 1680.0;
  series = series * iz2 + 1.0 / 1260.0;
  series = series * iz2 - 1.0 / 360.0;
  series = series * iz2 + 1.0 / 12.0;
  series *= iz;
  constexpr double kHalfLog2Pi = 0.91893853320467274178;
  return (z - 0.5) * DetLog(z) - z + kHalfLog2Pi + series - shift_log;
}

}  // namespace liftsim

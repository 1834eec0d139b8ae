#pragma once
// Two arithmetic helpers of the hot loops: a select without a branch, and a multiply-add whose
// rounding the code states rather than the compiler's contraction.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace nlgran::dem {

/// a if `c`, else b, by a bit mask: no branch. For tests whose outcome follows no pattern a
/// branch predictor can learn (whether a listed pair touches, whether a contact slides):
/// compilers turn `c ? a : b` into a branch when one side is costly or the result is stored.
inline double select_by_mask(bool c, double a, double b) {
  const std::uint64_t mask = std::uint64_t(0) - std::uint64_t(c);
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint64_t r = (ua & mask) | (ub & ~mask);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

/// a b + c: one fused operation (one rounding) where the CPU has FMA and the build targets it
/// (-march=native), the product rounded first where it does not: what GCC makes of a b + c when
/// it contracts. For code compiled without contraction (Engine::kick_drift_part) that writes out
/// each multiply-add GCC had contracted in an earlier form of the code, so that its results stay
/// those of that form whichever products the compiler would fuse now.
inline double mul_add(double a, double b, double c) {
#ifdef __FMA__
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}

}  // namespace nlgran::dem

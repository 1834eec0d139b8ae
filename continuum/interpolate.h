#pragma once
// Piecewise-linear interpolation of a profile f(x) (x increasing) at `at`, constant beyond the
// ends; NaN for an empty profile. One helper for every "model value at a DEM strip" and "reference
// at a coarse node".
#include <algorithm>
#include <limits>
#include <vector>

namespace nlgran::continuum {

inline double interpolate_linear(const std::vector<double>& x, const std::vector<double>& f, double at) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return f.front();
  if (it == x.end()) return f.back();
  const std::size_t k = std::size_t(it - x.begin());
  const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return (1 - w) * f[k - 1] + w * f[k];
}

}  // namespace nlgran::continuum

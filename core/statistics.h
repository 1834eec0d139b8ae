#pragma once
// Small statistics shared by the measurements.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace nlgran {

/// Sum of squared deviations from the mean.
inline double squared_deviations(const std::vector<double>& v) {
  double mean = 0;
  for (double d : v) mean += d;
  mean /= double(v.size());
  double var = 0;
  for (double d : v) var += (d - mean) * (d - mean);
  return var;
}

/// Sample standard deviation (n - 1 in the denominator); NaN for fewer than two values.
inline double standard_deviation(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(squared_deviations(v) / double(v.size() - 1));
}

/// Standard error of the mean of independent estimates (time blocks, groups of MSD origins):
/// std / sqrt(n); NaN for fewer than two.
inline double error_of_mean(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(squared_deviations(v) / double(v.size() - 1) / double(v.size()));
}

/// Median of the values (NaN for none).
inline double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace nlgran

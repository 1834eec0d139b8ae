#include "continuum/scaling_model.h"

#include <cmath>
#include <limits>

namespace nlgran::continuum {

std::vector<double> yield_points(const std::vector<double>& y, const std::vector<double>& mu, double mu_0) {
  std::vector<double> roots;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) {
    const double a = mu[i] - mu_0, b = mu[i + 1] - mu_0;
    if (a == 0) {
      if (roots.empty() || roots.back() != y[i]) roots.push_back(y[i]);
    } else if (a * b < 0) {
      roots.push_back(y[i] + (y[i + 1] - y[i]) * a / (a - b));
    }
  }
  if (!y.empty() && mu.back() == mu_0 && (roots.empty() || roots.back() != y.back())) roots.push_back(y.back());
  return roots;
}

double scaling_below_yield(double x, const ScalingParams& p) { return p.A_s / (x * x + p.B_s * std::sqrt(x)); }

ScalingResult scaling_inertial_number(const std::vector<double>& y, const std::vector<double>& mu,
                                      const ScalingParams& p) {
  ScalingResult out;
  out.yield_points = yield_points(y, mu, p.mu_0);
  const std::size_t n = y.size();
  out.inertial_number.assign(n, 0.0);
  bool unreached = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::fabs(mu[i] - p.mu_0);
    if (mu[i] > p.mu_0) {
      out.inertial_number[i] = p.above.inertial_number(mu[i]);
      continue;
    }
    if (out.yield_points.empty()) {
      unreached = true;
      continue;
    }
    double s = std::numeric_limits<double>::infinity();
    for (double y0 : out.yield_points) s = std::min(s, std::fabs(y[i] - y0));
    if (a > 0 && s > 0) {
      out.inertial_number[i] = p.A_s * a / (a * a * s * s + p.B_s * std::sqrt(a * s));
    } else {
      // At the yield point itself: the limit A_s sqrt(m) / B_s with m the local slope of mu.
      const std::size_t l = i > 0 ? i - 1 : i, r = i + 1 < n ? i + 1 : i;
      const double m = r > l ? std::fabs((mu[r] - mu[l]) / (y[r] - y[l])) : 0.0;
      out.inertial_number[i] = p.A_s * std::sqrt(m) / p.B_s;
    }
  }
  if (unreached) out.status = "ok (no yield point in the profile: I = 0 below yield)";
  return out;
}

}  // namespace nlgran::continuum

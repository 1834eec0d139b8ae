#include "dem/diffusivity_fit.h"

#include <algorithm>
#include <cmath>

namespace nlgran::dem {

namespace {
bool usable(double v) { return std::isfinite(v) && v > 0; }

/// Weighted fit of m = 2 D t + c over [lo, hi]; returns D (NaN if singular).
double fit_window(const std::vector<double>& t, const std::vector<double>& m, std::size_t lo,
                  std::size_t hi) {
  double sw = 0, st = 0, sm = 0, stt = 0, stm = 0;
  for (std::size_t k = lo; k <= hi; ++k) {
    if (!usable(m[k])) continue;
    const double w = 1.0 / (m[k] * m[k]);
    sw += w, st += w * t[k], sm += w * m[k], stt += w * t[k] * t[k], stm += w * t[k] * m[k];
  }
  const double det = sw * stt - st * st;
  if (!(det > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * (sw * stm - st * sm) / det;
}
}  // namespace

std::vector<double> local_exponent(const std::vector<double>& t, const std::vector<double>& m) {
  const std::size_t n = t.size();
  std::vector<double> a(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = k == 0 ? 0 : k - 1, r = k + 1 < n ? k + 1 : k;
    if (l == r || !usable(m[l]) || !usable(m[r])) continue;
    a[k] = std::log(m[r] / m[l]) / std::log(t[r] / t[l]);
  }
  return a;
}

DiffusivityFit fit_diffusivity(const std::vector<double>& t, const std::vector<double>& m,
                               const std::vector<std::vector<double>>& groups,
                               const DiffusivityCriteria& c) {
  DiffusivityFit fit;
  const std::size_t n = t.size();
  if (n < 3) return fit;
  const std::vector<double> alpha = local_exponent(t, m);
  auto allowed = [&](std::size_t k) {
    if (!usable(m[k])) return false;
    if (c.shear_rate > 0 && t[k] * c.shear_rate < c.min_strain) return false;
    return std::sqrt(m[k]) <= c.max_displacement;
  };
  auto diffusive = [&](std::size_t k) {
    return allowed(k) && std::isfinite(alpha[k]) && std::fabs(alpha[k] - 1) <= c.slope_tolerance;
  };
  // latest contiguous run of diffusive lags
  std::size_t hi = n, lo = n;
  for (std::size_t k = n; k-- > 0;) {
    if (diffusive(k)) {
      if (hi == n) hi = k;
      lo = k;
    } else if (hi != n) {
      if (hi - lo + 1 >= 3) break;
      hi = lo = n;  // too short: keep looking earlier
    }
  }
  if (hi != n && hi - lo + 1 >= 3) {
    fit.diffusive = true;
  } else {
    // fallback: the last three allowed lags, flagged as not diffusive
    std::vector<std::size_t> ok;
    for (std::size_t k = 0; k < n; ++k)
      if (allowed(k)) ok.push_back(k);
    if (ok.size() < 3) return fit;
    lo = ok[ok.size() - 3];
    hi = ok.back();
  }
  fit.t_min = t[lo];
  fit.t_max = t[hi];
  fit.lags_used = int(hi - lo + 1);
  fit.value = fit_window(t, m, lo, hi);
  std::vector<double> per_group;
  for (const auto& g : groups) {
    const double d = fit_window(t, g, lo, hi);
    if (std::isfinite(d)) per_group.push_back(d);
  }
  if (per_group.size() >= 2) {
    double mean = 0;
    for (double d : per_group) mean += d;
    mean /= double(per_group.size());
    double var = 0;
    for (double d : per_group) var += (d - mean) * (d - mean);
    fit.err = std::sqrt(var / double(per_group.size() - 1) / double(per_group.size()));
  }
  // caging: dip of alpha between the ballistic regime and the diffusive window
  std::size_t start = n;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(alpha[k]) && alpha[k] < 1.5) {
      start = k;
      break;
    }
  fit.alpha_min = 1;
  for (std::size_t k = start; k < lo && k < n; ++k)
    if (std::isfinite(alpha[k])) fit.alpha_min = std::min(fit.alpha_min, alpha[k]);
  fit.caged = fit.alpha_min < c.caging_alpha;
  return fit;
}

}  // namespace nlgran::dem

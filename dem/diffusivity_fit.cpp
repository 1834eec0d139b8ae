#include "dem/diffusivity_fit.h"

#include <algorithm>
#include <cmath>

#include "core/statistics.h"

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
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.alpha.assign(n, nan);
  fit.alpha_err.assign(n, nan);
  if (n < 3) return fit;
  const std::vector<double> alpha = local_exponent(t, m);
  fit.alpha = alpha;
  // alpha's error from the groups of origins, and the lags it can be trusted at
  std::vector<std::vector<double>> group_alpha;
  for (const auto& g : groups) group_alpha.push_back(local_exponent(t, g));
  std::size_t trusted = n;  // number of trusted lags
  std::vector<double> at_lag;
  for (std::size_t k = 0; k < n; ++k) {
    at_lag.clear();
    for (const auto& a : group_alpha)
      if (std::isfinite(a[k])) at_lag.push_back(a[k]);
    fit.alpha_err[k] = error_of_mean(at_lag);
    if (trusted == n && (t[k] > c.max_trusted_lag || (usable(m[k]) && std::sqrt(m[k]) > c.max_displacement)))
      trusted = k;
  }
  if (trusted < 3) trusted = std::min<std::size_t>(n, 3);
  fit.trusted_until = t[trusted - 1];
  // onset of diffusion: from here on every trusted lag has |alpha - 1| <= onset_tolerance
  std::size_t onset = trusted;
  for (std::size_t k = trusted; k-- > 0;) {
    const double err = std::isfinite(fit.alpha_err[k]) ? fit.alpha_err[k] : 0.0;
    if (!(std::isfinite(alpha[k]) && std::fabs(alpha[k] - 1) <= c.onset_tolerance + 2 * err)) break;
    onset = k;
  }
  if (onset < trusted) fit.onset_time = t[onset];
  // caging: a significant sub-diffusive dip of alpha after the ballistic regime, before the onset
  std::size_t start = trusted;
  for (std::size_t k = 0; k < trusted; ++k)
    if (std::isfinite(alpha[k]) && alpha[k] < 1.5) {
      start = k;
      break;
    }
  // the exponent over a decade of lags centred at k, and its error from the groups
  auto decade_exponent = [&](const std::vector<double>& curve, std::size_t k) {
    std::size_t l = k, r = k;
    while (l > 0 && t[l - 1] >= t[k] / std::sqrt(10.0)) --l;
    while (r + 1 < trusted && t[r + 1] <= t[k] * std::sqrt(10.0)) ++r;
    if (r == l || !usable(curve[l]) || !usable(curve[r])) return nan;
    return std::log(curve[r] / curve[l]) / std::log(t[r] / t[l]);
  };
  fit.alpha_min = 1;
  std::size_t dip = n;
  for (std::size_t k = start; k < std::min(onset, trusted); ++k) {
    const double a = decade_exponent(m, k);
    if (std::isfinite(a) && a < fit.alpha_min) fit.alpha_min = a, dip = k;
  }
  if (dip < n) {
    std::vector<double> per_group;
    for (const auto& g : groups) {
      const double a = decade_exponent(g, dip);
      if (std::isfinite(a)) per_group.push_back(a);
    }
    const double err = error_of_mean(per_group);
    fit.alpha_min_err = std::isfinite(err) ? err : 0.0;
    fit.alpha_min_time = t[dip];
    fit.caged = fit.alpha_min + 2 * fit.alpha_min_err < c.caging_alpha && usable(m[dip]) && m[dip] < c.cage_msd_limit;
  }
  auto allowed = [&](std::size_t k) {
    if (k >= trusted || !usable(m[k])) return false;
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
  if (per_group.size() >= 2) fit.err = error_of_mean(per_group);
  return fit;
}

}  // namespace nlgran::dem

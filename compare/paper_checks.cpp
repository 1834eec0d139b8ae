#include "compare/paper_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace nlgran::compare {

namespace {
double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double a = std::log(x[k]), b = std::log(y[k]);
    sx += a, sy += b, sxx += a * a, sxy += a * b;
  }
  const double det = n * sxx - sx * sx;
  return det > 0 ? (n * sxy - sx * sy) / det : std::numeric_limits<double>::quiet_NaN();
}
const std::vector<double>* column(const ProfileTable& p, const char* name) {
  auto it = p.columns.find(name);
  return it == p.columns.end() ? nullptr : &it->second.value;
}
}  // namespace

PaperChecks paper_checks(const ProfileTable& dem, const ScoreOptions& o) {
  PaperChecks out;
  const auto *mu = column(dem, "mu"), *D = column(dem, "diffusivity"), *rate = column(dem, "shear_rate"),
             *dv = column(dem, "dv"), *I = column(dem, "inertial_number"), *syy = column(dem, "sigma_yy"),
             *caged = column(dem, "caged");
  if (!mu || !D || !rate || !dv || !I || !syy || !caged) return out;
  std::vector<double> d_rate_above, d_rate_below, d_dv_above, I_low, dv_low, I_high, dv_high;
  int caged_below = 0, below = 0, caged_above = 0, above = 0;
  double mu_caged_max = -1;
  for (std::size_t k : scored_strips(dem, o)) {
    const bool is_above = (*mu)[k] > o.mu_s;
    const double g = std::fabs((*rate)[k]);
    if ((*D)[k] > 0 && g > 0) (is_above ? d_rate_above : d_rate_below).push_back((*D)[k] / g);
    if (is_above && (*D)[k] > 0 && (*dv)[k] > 0) d_dv_above.push_back((*D)[k] / (*dv)[k]);
    if ((*I)[k] > 0 && (*dv)[k] > 0 && (*syy)[k] > 0) {
      const double scaled = (*dv)[k] / std::sqrt((*syy)[k]);  // dv t_i / d
      ((*I)[k] < 1e-2 ? I_low : I_high).push_back((*I)[k]);
      ((*I)[k] < 1e-2 ? dv_low : dv_high).push_back(scaled);
    }
    const bool c = (*caged)[k] > 0.5;
    if (is_above) ++above, caged_above += c;
    else ++below, caged_below += c;
    if (c) mu_caged_max = std::max(mu_caged_max, (*mu)[k]);
  }
  double mu_free_min = std::numeric_limits<double>::infinity();
  for (std::size_t k : scored_strips(dem, o))
    if ((*caged)[k] < 0.5 && (*mu)[k] > mu_caged_max) mu_free_min = std::min(mu_free_min, (*mu)[k]);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.values["D_over_d2_shear_rate_above"] = median(d_rate_above);
  out.values["D_over_d2_shear_rate_below"] = median(d_rate_below);
  out.values["D_over_dv_d_above"] = median(d_dv_above);
  out.values["dv_slope_low_I"] = log_slope(I_low, dv_low);
  out.values["dv_slope_high_I"] = log_slope(I_high, dv_high);
  out.values["caged_fraction_below"] = below ? double(caged_below) / below : nan;
  out.values["caged_fraction_above"] = above ? double(caged_above) / above : nan;
  out.values["mu_0_from_caging"] =
      mu_caged_max >= 0 && std::isfinite(mu_free_min) ? 0.5 * (mu_caged_max + mu_free_min) : nan;
  // cage escapes (when the run recorded them): nu / shear rate, the study's claim nu ~ shear rate
  if (const auto* nu = column(dem, "cage_escape_rate")) {
    std::vector<double> below_ratio, above_ratio;
    for (std::size_t k : scored_strips(dem, o)) {
      const double g = std::fabs((*rate)[k]);
      if ((*nu)[k] > 0 && g > 0) ((*mu)[k] > o.mu_s ? above_ratio : below_ratio).push_back((*nu)[k] / g);
    }
    out.values["nu_over_shear_rate_below"] = median(below_ratio);
    out.values["nu_over_shear_rate_above"] = median(above_ratio);
  }
  out.strips["above"] = above;
  out.strips["below"] = below;
  out.strips["low_I"] = int(I_low.size());
  out.strips["high_I"] = int(I_high.size());
  return out;
}

}  // namespace nlgran::compare

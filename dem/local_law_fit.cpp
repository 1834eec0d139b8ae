#include "dem/local_law_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nlgran::dem {

LocalLawFit fit_local_law(const std::vector<LocalLawPoint>& p) {
  if (p.size() < 2) throw std::invalid_argument("the local-law fit needs at least two runs");
  double i_min = p[0].inertial_number, i_max = i_min;
  for (const auto& q : p) i_min = std::min(i_min, q.inertial_number), i_max = std::max(i_max, q.inertial_number);
  if (!(i_max > i_min)) throw std::invalid_argument("the local-law fit needs two different inertial numbers");

  LocalLawFit fit;
  fit.points = int(p.size());
  double b = 1.0;
  for (int iter = 0; iter < 20; ++iter) {
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& q : p) {
      double var = q.mu_err * q.mu_err + b * b * q.inertial_number_err * q.inertial_number_err;
      if (!(var > 0)) var = 1e-12;
      const double w = 1.0 / var;
      sw += w, sx += w * q.inertial_number, sy += w * q.mu;
      sxx += w * q.inertial_number * q.inertial_number, sxy += w * q.inertial_number * q.mu;
    }
    const double det = sw * sxx - sx * sx;
    const double b_new = (sw * sxy - sx * sy) / det;
    fit.mu_s = (sxx * sy - sx * sxy) / det;
    fit.b = b_new;
    fit.mu_s_err = std::sqrt(sxx / det);
    fit.b_err = std::sqrt(sw / det);
    const bool converged = std::fabs(b_new - b) < 1e-10 * (1 + std::fabs(b));
    b = b_new;
    if (converged) break;
  }
  double chi2 = 0;
  for (const auto& q : p) {
    double var = q.mu_err * q.mu_err + b * b * q.inertial_number_err * q.inertial_number_err;
    if (!(var > 0)) var = 1e-12;
    const double r = q.mu - fit.mu_s - fit.b * q.inertial_number;
    chi2 += r * r / var;
  }
  const int dof = int(p.size()) - 2;
  fit.chi2_per_dof = dof > 0 ? chi2 / dof : 0;
  if (dof > 0 && fit.chi2_per_dof > 1) {
    const double s = std::sqrt(fit.chi2_per_dof);
    fit.mu_s_err *= s;
    fit.b_err *= s;
  }
  return fit;
}

}  // namespace nlgran::dem

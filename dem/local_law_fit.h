#pragma once
// Fit of the local law mu = mu_s + b I to a set of PS runs (DESIGN 1.5).
// Weighted least squares with the effective variance s_k^2 = err_mu_k^2 + b^2 err_I_k^2
// (iterated on b). Parameter errors from the covariance, scaled by sqrt(chi^2/dof) when the
// scatter exceeds the error bars (dof > 0).
#include <vector>

namespace nlgran::dem {

struct LocalLawPoint {
  double inertial_number, inertial_number_err;
  double mu, mu_err;
};

struct LocalLawFit {
  double mu_s = 0, mu_s_err = 0;
  double b = 0, b_err = 0;
  double chi2_per_dof = 0;
  int points = 0;
};

/// Throws std::invalid_argument with fewer than two distinct inertial numbers.
LocalLawFit fit_local_law(const std::vector<LocalLawPoint>& points);

}  // namespace nlgran::dem

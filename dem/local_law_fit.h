#pragma once
// Fits of the local law to a set of PS runs: linear mu = mu_s + b I, and the concave form of
// Jop, Forterre & Pouliquen (Nature 441, 727, 2006).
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

/// The concave law mu = mu_s + (mu_2 - mu_s) / (1 + I_0 / I) (Jop, Forterre & Pouliquen 2006),
/// fitted by Levenberg-Marquardt on mu_s, ln(mu_2 - mu_s), ln I_0 with the same effective
/// variance (the slope d mu / d I at each point); errors from the covariance, scaled by
/// sqrt(chi^2/dof) when the scatter exceeds the error bars. `ok` is false if the fit failed or
/// the data do not constrain it (fewer than three distinct I).
struct JopLawFit {
  double mu_s = 0, mu_s_err = 0;
  double mu_2 = 0, mu_2_err = 0;
  double I_0 = 0, I_0_err = 0;
  double chi2_per_dof = 0;
  int points = 0;
  bool ok = false;
};
JopLawFit fit_jop_law(const std::vector<LocalLawPoint>& points);

}  // namespace nlgran::dem

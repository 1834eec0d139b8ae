#pragma once
// The scaling description of non-local flows (Kharel & Rognon; docs/reference.md, "Continuum
// models"), units d = 1:
//   I(y) = |mu - mu_0|^beta F(|mu - mu_0|^nu |y - y_0| / d),  beta = nu = 1,
// y_0 the nearest position where mu(y_0) = mu_0 (a root of the piecewise-linear mu(y); a flow
// may have several, as PF), and
//   below yield  F-(x) = A_s / (x^2 + B_s sqrt(x)),     above yield  the local law (F+ = c+ = 1/b
//   for the linear form).
// Below yield I = A_s a / (a^2 s^2 + B_s sqrt(a s)) with a = |mu - mu_0|, s = |y - y_0|; it stays
// finite as x -> 0 on a profile crossing mu_0 with slope m: I -> A_s sqrt(m) / B_s. A sub-yield
// layer with no yield point in the profile has no non-local flow from this description: I = 0.
#include <string>

#include "continuum/local_law.h"
#include <vector>

namespace nlgran::continuum {

struct ScalingParams {
  double mu_0 = 0.26;
  double A_s = 0.002;
  double B_s = 0.03;
  LocalLaw above;  ///< F+: above yield the local law (c+ = 1/b for the linear form)
};

/// The yield points y_0 of the piecewise-linear profile mu(y) (mu crosses or touches mu_0).
std::vector<double> yield_points(const std::vector<double>& y, const std::vector<double>& mu, double mu_0);

/// F-(x) = A_s / (x^2 + B_s sqrt x) for x > 0.
double scaling_below_yield(double x, const ScalingParams& p);

struct ScalingResult {
  std::vector<double> inertial_number;
  std::vector<double> yield_points;
  std::string status = "ok";
};

ScalingResult scaling_inertial_number(const std::vector<double>& y, const std::vector<double>& mu,
                                      const ScalingParams& p);

}  // namespace nlgran::continuum

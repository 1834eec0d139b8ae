#pragma once
// The local mu(I) law (DESIGN 1.4; units d = rho = 1, pressure in P_w):
//   I = (mu - mu_s) / b for mu > mu_s, else 0;   shear rate = I sqrt(P) / d;
//   local fluidity g_loc = shear rate / mu = sqrt(P) (mu - mu_s) / (b mu)   (0 below yield).
#include <cmath>

namespace nlgran::continuum {

struct LocalLaw {
  double mu_s = 0.26;  ///< yield stress ratio
  double b = 1.1;      ///< slope of mu(I)

  bool above_yield(double mu) const { return mu > mu_s && mu > 0; }
  double inertial_number(double mu) const { return above_yield(mu) ? (mu - mu_s) / b : 0.0; }
  double fluidity(double mu, double pressure) const {
    return above_yield(mu) ? std::sqrt(pressure) * (mu - mu_s) / (b * mu) : 0.0;
  }
};

}  // namespace nlgran::continuum

#include "dem/restitution.h"

#include <cmath>
#include <stdexcept>

#include "core/units.h"

namespace nlgran::dem {

double clamped_restitution(double zeta) {
  if (zeta <= 0) return 1.0;
  const double omega = std::sqrt(1 - zeta * zeta);  // omega_0 = 1
  const double beta = zeta;
  const double t_star = (units::pi - std::atan2(2 * beta * omega, omega * omega - beta * beta)) / omega;
  return std::exp(-beta * t_star) *
         std::fabs(std::cos(omega * t_star) - beta / omega * std::sin(omega * t_star));
}

double minimum_restitution() { return clamped_restitution(0.999); }

double damping_ratio_for_restitution(double e) {
  if (e >= 1) return 0.0;
  if (e < minimum_restitution())
    throw std::domain_error("restitution below what an underdamped contact can give");
  double lo = 0, hi = 0.999;  // clamped_restitution decreases with zeta on [0, 1)
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (clamped_restitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double mean_collision_time(double k, double zeta) {
  const double m_eff = units::disk_mass(1.0) / 2;
  const double omega0 = std::sqrt(k / m_eff);
  return units::pi / (omega0 * std::sqrt(1 - zeta * zeta));
}

}  // namespace nlgran::dem

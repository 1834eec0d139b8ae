#pragma once
// The linear spring-dashpot contact law (grains.contact = "linear", the default).
//
//   normal:     f_n = max(0, k_n delta - eta_n v_n),  eta_n = 2 zeta sqrt(m_eff k_n)
//   tangential: Cundall-Strack spring, xi += v_t dt, f_t = -k_t xi, |f_t| <= mu_g f_n; while
//               sliding xi is rescaled to the cap (xi = -f_t / k_t).
// k_n = grains.stiffness (units P_w), k_t = grains.tangential_ratio k_n, mu_g = grains.friction.
//
// Damping from the restitution: because of the clamp f_n >= 0 the contact ends when f_n reaches
// 0, before the overlap closes, so the textbook e = exp(-pi zeta / sqrt(1 - zeta^2)) overestimates
// the restitution (for e = 0.5 it gives a measured e of 0.550). zeta is solved instead for the
// clamped collision to return e exactly (Schwager & Poeschel, Granular Matter 9, 465 (2007)):
//   omega = omega_0 sqrt(1 - zeta^2), beta = zeta omega_0,
//   the force vanishes at omega t* = pi - atan2(2 beta omega, omega^2 - beta^2),
//   e = exp(-beta t*) |cos(omega t*) - (beta/omega) sin(omega t*)|.
// zeta depends on e only: e is the same for every pair and every impact velocity.
// Collision time (for dt): t_c = pi / (omega_0 sqrt(1 - zeta^2)) for two grains of the mean
// diameter d = 1, omega_0 = sqrt(k_n / m_eff).
//
// The first step of a contact: the dashpot force jumps from 0 to eta |v_n| when a contact opens.
// A velocity-Verlet force sample at t_{k+1} stands for the impulse over [t_{k+1/2}, t_{k+3/2}],
// but the contact opened at t_touch = t_{k+1} - overlap/|v_n|, anywhere in the last step:
// weighting the first sample by (t_{k+3/2} - t_touch)/dt = 1/2 + overlap/(|v_n| dt) gives the
// dashpot impulse of the opening step exactly, and removes an O(dt) error of the restitution that
// depends on the phase of the impact within a step (measured: 0.4959..0.4990 for e = 0.5 without it).
#include <cmath>

#include "core/scene.h"
#include "dem/contact_force.h"

namespace nlgran::dem {

/// Restitution of a clamped linear spring-dashpot collision with damping ratio zeta in [0, 1).
double clamped_restitution(double damping_ratio);
/// Damping ratio zeta in [0, 1) whose clamped collision has restitution e; std::domain_error
/// below minimum_restitution().
double damping_ratio_for_restitution(double restitution);

struct LinearLaw {
  static constexpr const char* kName = "linear";
  double normal_stiffness = 1000;     ///< k_n = E (units P_w)
  double tangential_stiffness = 500;  ///< k_t
  double damping_ratio = 0.0;         ///< zeta
  double friction = 0.5;              ///< mu_g
  double damping_prefactor = 0.0;     ///< 2 zeta sqrt(k_n): eta_n = prefactor * sqrt(m_eff)

  static LinearLaw from_scene(const GrainParams& g);
  /// Smallest restitution reachable with an underdamped clamped contact.
  static double minimum_restitution();
  /// Binary collision time of two grains of the mean diameter (dt = dt_fraction times this).
  double collision_time() const;

  /// Weight of the dashpot on the first step of a contact (see above).
  static double first_step_weight(double overlap, double normal_velocity, double dt) {
    if (normal_velocity >= 0) return 1.0;
    const double w = 0.5 + overlap / (-normal_velocity * dt);
    return w < 1.5 ? w : 1.5;
  }

  /// What force() reads of a pair's masses, derived once per pair at each list build:
  /// sqrt(m_eff), for the dashpot.
  static double mass_term(double effective_mass) { return std::sqrt(effective_mass); }

  /// Elastic energy stored in an overlap.
  double elastic_energy(double overlap, double /*effective_radius*/) const {
    return 0.5 * normal_stiffness * overlap * overlap;
  }

  /// Force on grain i of a contact with overlap > 0; updates the tangential history.
  /// mass_term: the pair's mass_term(m_eff). kMaskedCap: see capped_tangential_spring.
  template <bool kMaskedCap = true>
  ContactForce force(double overlap, double normal_velocity, double tangential_velocity, double mass_term,
                     double /*effective_radius*/, double dt, double& tangential_displacement,
                     double damping_weight) const {
    const double eta = damping_weight * damping_prefactor * mass_term;  // mass_term = sqrt(m_eff)
    double fn = normal_stiffness * overlap - eta * normal_velocity;
    fn = fn > 0 ? fn : 0;
    return {fn, capped_tangential_spring<kMaskedCap>(tangential_stiffness, tangential_velocity, dt, friction * fn,
                                         tangential_displacement)};
  }
};

}  // namespace nlgran::dem

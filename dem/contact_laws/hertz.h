#pragma once
// The Hertz-Mindlin contact law (grains.contact = "hertz"), as LAMMPS's `pair granular hertz
// ... damping tsuji tangential mindlin` writes it, with the damping calibrated here.
//
//   contact radius  a = sqrt(R_eff delta),  R_eff = a_i a_j / (a_i + a_j)
//   normal:         f_n = max(0, k_n a delta - eta_n v_n),  eta_n = alpha sqrt(m_eff k_n a)
//   tangential:     Mindlin spring of stiffness k_t a: xi += v_t dt, f_t = -k_t a xi,
//                   |f_t| <= mu_g f_n; while sliding xi is rescaled to the cap (xi = -f_t/(k_t a)).
// k_n = grains.stiffness in the pressure unit of the geometry (f_n / (k_n d^2) is dimensionless
// in 2D as in LAMMPS's units), k_t = grains.tangential_ratio k_n, mu_g = grains.friction.
//
// Restitution. With this dashpot (Tsuji et al., Powder Technol. 71, 239 (1992)) the collision
// equation m_eff delta'' = -f_n is invariant under delta -> lambda delta, t -> lambda^(-1/4) t,
// so the restitution depends on alpha alone: it is the same at every impact velocity, for every
// pair of sizes and masses, and `grains.restitution` is that one number. alpha is solved for the
// clamped collision (f_n >= 0) to return e, by integrating the dimensionless collision
// u'' = -max(0, u^(3/2) + alpha u^(1/4) u') (RK4, step 1e-4) and a safeguarded secant on alpha.
// (Tsuji's fit alpha(e), which LAMMPS uses for `damping tsuji`, was made for another stiffness
// convention: in this equation its alpha(0.5) = 0.3407 gives e = 0.646.)
// Collision time (for dt): the duration of that collision for two grains of the mean diameter
// (m_eff = pi/8, R_eff = 1/4) at the impact velocity sqrt(P/rho) = 1:
//   t_c = tau(alpha) (m_eff / (k_n sqrt(R_eff)))^(2/5) v^(-1/5),  tau(0) = 3.218.
// A slower impact lasts longer (t_c ~ v^(-1/5)), so dt is set by the fastest typical impacts.
// The first step of a contact: the dashpot force rises as (t - t_touch)^(1/4), steeply, so the
// first velocity-Verlet sample at t_{k+1} (standing for the impulse over [t_{k+1/2}, t_{k+3/2}])
// misjudges it by an amount that depends on where in the step the contact opened. Weighting that
// sample by the exact ratio of the impulse to the sample,
//   w = (4/5) (s + dt/2)^(5/4) / (s^(1/4) dt),  s = t_{k+1} - t_touch = overlap / |v_n|,
// removes it (as the linear law's weight does for its jump).
#include <cmath>

#include "core/scene.h"
#include "dem/contact_force.h"

namespace nlgran::dem {

/// The dimensionless clamped Hertz-Tsuji collision: restitution and duration for `alpha`.
struct HertzCollision {
  double restitution, duration;
};
HertzCollision hertz_collision(double alpha);

struct HertzLaw {
  static constexpr const char* kName = "hertz";
  double normal_stiffness = 1000;     ///< k_n (pressure unit of the geometry)
  double tangential_stiffness = 500;  ///< k_t: the Mindlin stiffness is k_t a
  double alpha = 0.0;                 ///< Tsuji damping coefficient
  double friction = 0.5;              ///< mu_g
  double duration = 3.218;            ///< dimensionless collision time tau(alpha)

  static HertzLaw from_scene(const GrainParams& g);
  /// The damping coefficient alpha whose clamped collision returns e; std::domain_error below
  /// minimum_restitution().
  static double alpha_for_restitution(double e);
  static double minimum_restitution();
  double collision_time() const;

  /// Elastic energy stored in an overlap: the integral of k_n sqrt(R_eff delta) delta.
  double elastic_energy(double overlap, double effective_radius) const {
    return 0.4 * normal_stiffness * std::sqrt(effective_radius) * std::pow(overlap, 2.5);
  }

  /// What force() reads of a pair's masses, derived once per pair at each list build: m_eff itself
  /// (the dashpot takes sqrt(m_eff k_n a), with a per contact).
  static double mass_term(double effective_mass) { return effective_mass; }

  static double first_step_weight(double overlap, double normal_velocity, double dt) {
    if (normal_velocity >= 0) return 1.0;
    const double s = overlap / -normal_velocity;
    const double w = 0.8 * std::pow(s + 0.5 * dt, 1.25) / (std::sqrt(std::sqrt(s)) * dt);
    return w < 1e6 ? w : 1e6;
  }

  /// mass_term: the pair's mass_term(m_eff). kMaskedCap: see capped_tangential_spring.
  template <bool kMaskedCap = true>
  ContactForce force(double overlap, double normal_velocity, double tangential_velocity, double mass_term,
                     double effective_radius, double dt, double& tangential_displacement, double damping_weight) const {
    const double a = std::sqrt(effective_radius * overlap);
    const double k = normal_stiffness * a;
    double fn = k * overlap - damping_weight * alpha * std::sqrt(mass_term * k) * normal_velocity;
    fn = fn > 0 ? fn : 0;
    return {fn, capped_tangential_spring<kMaskedCap>(tangential_stiffness * a, tangential_velocity, dt, friction * fn,
                                         tangential_displacement)};
  }
};

}  // namespace nlgran::dem

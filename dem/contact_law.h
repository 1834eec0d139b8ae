#pragma once
// The contact law (DESIGN 1.1), one value type and one pure function, used for every pair.
//
//   normal:     f_n = max(0, k_n delta - eta_n v_n),  eta_n = 2 zeta sqrt(m_eff k_n)
//   tangential: Cundall-Strack spring, xi += v_t dt, f_t = -k_t xi, |f_t| <= mu_g f_n; while
//               sliding xi is rescaled to the cap (xi = -f_t / k_t).
// Geometry convention for a pair (i, j): n = (x_i - x_j)/|x_i - x_j| points from j to i,
// t = z x n = (-n_y, n_x); v_n = (v_i - v_j).n (< 0 approaching); v_t is the tangential
// velocity of i's contact point relative to j's. Forces returned act on i along n and t; j gets
// the opposite. 2D: the history xi is a scalar along t, which the contact rotates with n, and is
// symmetric under exchange of i and j. Units: k in P_w, forces in P_w d, lengths in d.
#include <cmath>

#include "core/scene.h"
#include "dem/restitution.h"

namespace nlgran::dem {

struct ContactLaw {
  double normal_stiffness = 1000;     ///< k_n = E (units P_w)
  double tangential_stiffness = 500;  ///< k_t
  double damping_ratio = 0.0;         ///< zeta
  double friction = 0.5;              ///< mu_g
  double damping_prefactor = 0.0;     ///< 2 zeta sqrt(k_n): eta_n = prefactor * sqrt(m_eff)

  static ContactLaw from_material(const GrainParams& g) {
    ContactLaw law;
    law.normal_stiffness = g.stiffness;
    law.tangential_stiffness = g.tangential_ratio * g.stiffness;
    law.damping_ratio = damping_ratio_for_restitution(g.restitution);
    law.friction = g.friction;
    law.damping_prefactor = 2 * law.damping_ratio * std::sqrt(g.stiffness);
    return law;
  }
};

struct ContactForce {
  double normal;      ///< along n, >= 0
  double tangential;  ///< along t
};

/// Force on grain i of a contact with overlap `overlap` > 0. Updates the tangential history.
/// `damping_weight` is 1 except on the first step of a contact (see onset_damping_weight).
inline ContactForce contact_force(const ContactLaw& law, double overlap, double normal_velocity,
                                  double tangential_velocity, double effective_mass, double dt,
                                  double& tangential_displacement, double damping_weight = 1.0) {
  const double eta = damping_weight * law.damping_prefactor * std::sqrt(effective_mass);
  double fn = law.normal_stiffness * overlap - eta * normal_velocity;
  fn = fn > 0 ? fn : 0;
  double xi = tangential_displacement + tangential_velocity * dt;
  double ft = -law.tangential_stiffness * xi;
  const double cap = law.friction * fn;
  if (std::fabs(ft) > cap) {
    ft = std::copysign(cap, ft);
    xi = law.tangential_stiffness > 0 ? -ft / law.tangential_stiffness : 0.0;
  }
  tangential_displacement = xi;
  return {fn, ft};
}

/// The dashpot force jumps from 0 to eta |v_n| when a contact opens. A velocity-Verlet force
/// sample at t_{k+1} stands for the impulse over [t_{k+1/2}, t_{k+3/2}], but the contact opened at
/// t_touch = t_{k+1} - overlap/|v_n|, anywhere in the last step: weighting the first sample by
/// (t_{k+3/2} - t_touch)/dt = 1/2 + overlap/(|v_n| dt) gives the dashpot impulse of the opening
/// step exactly, and removes an O(dt) error of the restitution that depends on the phase of the
/// impact within a step (measured: 0.4959..0.4990 for e = 0.5 without it).
inline double onset_damping_weight(double overlap, double normal_velocity, double dt) {
  if (normal_velocity >= 0) return 1.0;
  const double w = 0.5 + overlap / (-normal_velocity * dt);
  return w < 1.5 ? w : 1.5;
}

}  // namespace nlgran::dem

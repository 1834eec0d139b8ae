#pragma once
// What every contact law returns (dem/contact_laws/): the force on grain i of a pair (i, j).
// Geometry convention: n = (x_i - x_j)/|x_i - x_j| points from j to i, t = z x n = (-n_y, n_x);
// v_n = (v_i - v_j).n (< 0 approaching); v_t is the tangential velocity of i's contact point
// relative to j's. Forces act on i along n and t; j gets the opposite. 2D: the tangential history
// xi is a scalar along t, which the contact rotates with n, and is symmetric under exchange of i
// and j. Units: stiffness in P_w, forces in P_w d, lengths in d.
#include <cmath>

#include "dem/arithmetic.h"

namespace nlgran::dem {

struct ContactForce {
  double normal;      ///< along n, >= 0
  double tangential;  ///< along t
};

/// The tangential spring with the Coulomb cap that both laws use: the history grows by v_t dt,
/// f_t = -k xi, |f_t| <= cap; while sliding the history is rescaled to the cap (xi = -f_t / k).
/// Returns f_t and updates the history. kMasked: sliding or not chosen by a mask (the force pass's
/// by-block loop: sliding follows no order a predictor learns in a large system; masking it and
/// the row sums made that loop 12% faster at 57.8k grains) or by a branch (its by-row loop,
/// for small systems, whose predictor learns it). The same result either way.
template <bool kMasked = true>
inline double capped_tangential_spring(double stiffness, double tangential_velocity, double dt, double cap,
                                       double& tangential_displacement) {
  const double xi = tangential_displacement + tangential_velocity * dt;
  const double ft = -stiffness * xi;
  if constexpr (kMasked) {
    const bool slides = std::fabs(ft) > cap;
    const double ft_slide = std::copysign(cap, ft);
    const double xi_slide = stiffness > 0 ? -ft_slide / stiffness : 0.0;
    tangential_displacement = select_by_mask(slides, xi_slide, xi);
    return select_by_mask(slides, ft_slide, ft);
  } else {
    if (std::fabs(ft) > cap) {
      const double ft_slide = std::copysign(cap, ft);
      tangential_displacement = stiffness > 0 ? -ft_slide / stiffness : 0.0;
      return ft_slide;
    }
    tangential_displacement = xi;
    return ft;
  }
}

}  // namespace nlgran::dem

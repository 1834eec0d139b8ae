#pragma once
// Boundary policy of the walled flows (PSG, PF): periodic in x with period L, open in y (the
// rough walls, made of immobile grains, close the flow). Same interface as LeesEdwardsBox.
// `height` and `shear_velocity` only define the reference streaming field
// u = (shear_velocity / height) (y - height/2) e_x that the Verlet-list criterion measures
// displacements against (PSG: the mean shear v_w / H; PF: none).
#include <cmath>

#include "dem/arithmetic.h"
#include "dem/neighbor_list.h"

namespace nlgran::dem {

struct PeriodicXBox {
  double length = 0;
  double height = 0;
  double shear_velocity = 0;
  /// The list's rebuild bound also uses the spread of the displacements (engine.h): the flow between
  /// the walls moves on the whole (a Poiseuille plug past walls at rest), which the streaming field
  /// does not follow.
  static constexpr bool kSpreadBound = true;

  inline void minimum_image(double& dx, double&, double&) const { nearest_periodic_image(dx, length); }

  /// Put a grain back into [0, L) in x; y is open: returns 0 (no periodic crossing in y).
  inline int wrap(double& x, double&, double&) const {
    const double back = mul_add(-length, std::floor(x / length), x);  // a select, as LeesEdwardsBox::wrap
    x = (x >= length) | (x < 0) ? back : x;
    return 0;
  }

  void advance(double) {}

  BoxImages images() const { return {length, height, false, 0.0}; }
};

}  // namespace nlgran::dem

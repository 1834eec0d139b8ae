#pragma once
// Boundary policy for bi-periodic plane shear: Lees-Edwards images (Lees & Edwards 1972).
// The image of the box above is shifted by `offset` in x and moves at `shear_velocity` = shear
// rate * H relative to the box, so a grain leaving through the top re-enters at the bottom with
// x -= offset and v_x -= shear_velocity. Pair geometry uses the minimum image, so a contact keeps
// its identity (and its tangential history) when one of its grains crosses y = 0 or y = H.
// A boundary policy is: minimum_image (pair displacement and velocity shift), wrap (put a grain
// back in the box) and images() (what the neighbour search needs).
#include <cmath>

#include "dem/arithmetic.h"
#include "dem/neighbor_list.h"

namespace nlgran::dem {

struct LeesEdwardsBox {
  double length = 0;          ///< L, periodic in x
  double height = 0;          ///< H, periodic in y with the Lees-Edwards shift
  double offset = 0;          ///< x shift of the image above, in [0, L)
  double shear_velocity = 0;  ///< velocity of the image above relative to the box, shear rate * H
  /// The list's rebuild bound does not use the spread of the displacements (engine.h): measured
  /// against the streaming field, plane shear's have no common drift to take out. With it the 3.6k
  /// bench rebuilt no less often (469 against 518 steps, along another trajectory) and ran 1.1%
  /// slower (medians of 7).
  static constexpr bool kSpreadBound = false;

  /// Turn x_i - x_j, y_i - y_j, vx_i - vx_j into the minimum-image pair values.
  inline void minimum_image(double& dx, double& dy, double& dvx) const {
    if (dy > 0.5 * height) {
      dy -= height;
      dx -= offset;
      dvx -= shear_velocity;
    } else if (dy < -0.5 * height) {
      dy += height;
      dx += offset;
      dvx += shear_velocity;
    }
    nearest_periodic_image(dx, length);
  }

  /// Put a grain back into [0, L) x [0, H); returns the change of its y image count.
  inline int wrap(double& x, double& y, double& vx) const {
    // selects, not branches: no branch per grain in the drift (Engine::kick_drift_part; GCC 12 does
    // not vectorise that loop even so). The multiply-add is written out: the drift does not contract.
    const bool up = y >= height, down = y < 0, crosses = up | down;
    const double s = up ? -1.0 : 1.0;  // the products below are exact
    y = crosses ? y + s * height : y;
    x = crosses ? x + s * offset : x;
    vx = crosses ? vx + s * shear_velocity : vx;
    const double back = mul_add(-length, std::floor(x / length), x);
    x = (x >= length) | (x < 0) ? back : x;
    return int(up) - int(down);
  }

  /// Advance the image shift by one time step.
  void advance(double dt) {
    offset += shear_velocity * dt;
    offset -= length * std::floor(offset / length);
  }

  BoxImages images() const { return {length, height, true, offset}; }
};

}  // namespace nlgran::dem

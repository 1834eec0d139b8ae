#pragma once
// The stress across a flow, the input of every continuum model (docs/reference.md, "Continuum
// models"):
//   mu(y) = |sigma_xy| / sigma_yy, pressure(y) = sigma_yy (units of P_w), and the sign of the
//   velocity gradient dvx/dy that the shear stress drives (compression-positive stress:
//   dvx/dy has the sign of -sigma_xy).
// Two sources: a DEM run's measured strips, or the scene alone by statics.
#include <vector>

#include "continuum/grid.h"
#include "core/scene.h"

namespace nlgran::continuum {

struct StressProfile {
  std::vector<double> y, mu, pressure, shear_sign;  ///< same length; shear_sign is +1, -1 or 0

  std::size_t size() const { return y.size(); }
  /// Piecewise-linear interpolation of the signed shear stress and the pressure onto the grid
  /// nodes (constant beyond the first and last samples); mu and the sign follow from them.
  StressProfile on(const Grid& grid) const;
};

/// The sign of dvx/dy driven by a shear stress sigma_xy (compression positive): -sign(sigma_xy),
/// 0 where sigma_xy = 0 (the centre of a Poiseuille flow).
inline double velocity_gradient_sign(double sigma_xy) { return sigma_xy > 0 ? -1.0 : (sigma_xy < 0 ? 1.0 : 0.0); }

/// From measured strips: y (strip centres), sigma_xy and sigma_yy. Strips with sigma_yy <= 0
/// (empty) are skipped; throws std::invalid_argument if fewer than two remain.
StressProfile stress_from_strips(const std::vector<double>& y, const std::vector<double>& sigma_xy,
                                 const std::vector<double>& sigma_yy);

/// Statics on the grid's nodes (y = 0 at the bottom wall line, H = grid.top()):
///   PS:  uniform, sigma_yy = 1, mu = mu_s + b I (the imposed I through the local law);
///   PF:  sigma_xy = phi G (y - H/2), sigma_yy = 1;
///   PSG: sigma_xy = -tau (uniform), sigma_yy = 1 + phi G (H - y); tau from the wall velocity
///        (see wall_shear_stress.h), here given.
StressProfile plane_shear_statics(const Grid& grid, double mu);
StressProfile poiseuille_statics(const Grid& grid, double phi, double gravity);
StressProfile plane_shear_gravity_statics(const Grid& grid, double phi, double gravity, double tau);
/// Inclined plane (units rho = g = d = 1), the free surface at H = grid.top():
///   sigma_xy = -tan(theta) sigma_yy, sigma_yy = phi cos(theta) (H - y), floored at
///   phi cos(theta) * 1e-3 (the weight of a thousandth of a grain layer) so that the models'
///   sqrt(P) and 1/sqrt(P) stay finite at the surface node.
StressProfile inclined_plane_statics(const Grid& grid, double phi, double angle_degrees);
/// The same into an existing profile (its storage reused: for root finding on tau).
void plane_shear_gravity_statics(const Grid& grid, double phi, double gravity, double tau, StressProfile& out);

}  // namespace nlgran::continuum

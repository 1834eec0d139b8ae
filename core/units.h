#pragma once
// The one unit system of nlgran (docs/reference.md, "Units"):
//   length    mean grain diameter        d   = 1
//   density   2D grain density (mass/area) rho = 1   -> a grain of diameter d_i has mass
//             m_i = pi d_i^2 / 4 and moment of inertia m_i d_i^2 / 8
//   stress    reference (wall) pressure  P_w = 1
// Hence time is in inertial times t_i = d sqrt(rho / P_w) = 1, velocity in sqrt(P_w / rho),
// shear rate in 1/t_i (so an imposed inertial number I is the shear rate), force in P_w d
// (2D: force per unit depth), stiffness k_n = E in P_w (scene key `stiffness` = E / P_w).
#include <cmath>

namespace nlgran::units {

constexpr double pi = 3.14159265358979323846;

/// Area of a disk of diameter `diameter`.
inline double disk_area(double diameter) { return pi * diameter * diameter / 4.0; }
/// Mean area of disks with diameters uniform in [(1-p)d, (1+p)d]: pi/4 (1 + p^2/3).
inline double mean_disk_area(double polydispersity) {
  return pi / 4.0 * (1 + polydispersity * polydispersity / 3.0);
}
/// Mass of a disk (2D density rho = 1: mass = area).
inline double disk_mass(double diameter) { return disk_area(diameter); }
/// Moment of inertia of a uniform disk about its centre.
inline double disk_inertia(double diameter) { return disk_mass(diameter) * diameter * diameter / 8.0; }

}  // namespace nlgran::units

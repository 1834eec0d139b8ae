#pragma once
// Flowing grains as a structure of arrays (one std::vector per property, index = grain id).
// Units (core/units.h): d = rho = P_w = 1. Positions in d, velocities in sqrt(P_w/rho),
// angular velocity in 1/t_i, forces in P_w d, torques in P_w d^2.
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/staggered_allocator.h"
#include "core/state_archive.h"
#include "core/units.h"

namespace nlgran::dem {

/// A per-grain array: a vector whose large allocations start at staggered cache lines
/// (core/staggered_allocator.h), so that the loops over many such arrays do not thrash the cache.
template <class T>
using GrainArray = std::vector<T, StaggeredAllocator<T>>;

struct Grains {
  GrainArray<double> x, y;            ///< centre, wrapped into the box
  GrainArray<double> vx, vy, omega;   ///< translational and angular velocity
  GrainArray<double> fx, fy, torque;  ///< total force and torque of the last force pass
  GrainArray<double> radius;          ///< a_i = d_i / 2
  GrainArray<double> mass, inv_mass, inv_inertia;
  GrainArray<std::int32_t> image_y;   ///< periodic crossings in y: unwrapped y = y + image_y H
  GrainArray<std::uint32_t> id;       ///< creation index: stays with the grain when arrays are reordered

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inv_mass,
                    &inv_inertia})
      v->assign(n, 0.0);
    image_y.assign(n, 0);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = std::uint32_t(i);
  }

  /// Set grain i's diameter and the mass and inertia that follow from it (2D density 1).
  void set_diameter(std::size_t i, double diameter) {
    radius[i] = diameter / 2;
    mass[i] = units::disk_mass(diameter);
    inv_mass[i] = 1.0 / mass[i];
    inv_inertia[i] = 1.0 / units::disk_inertia(diameter);
  }

  template <class A>
  void state(A& a) {
    a.tag("grains");
    for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inv_mass, &inv_inertia}) a.io(*v);
    a.io(image_y);
    a.io(id);
  }

  /// After loading a checkpoint: every array of one length, ids a permutation, radii and masses
  /// positive.
  void check_state() const {
    const std::size_t n = x.size();
    for (auto* v : {&y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inv_mass, &inv_inertia})
      require_state(v->size() == n, "grain arrays of different lengths");
    require_state(image_y.size() == n && id.size() == n, "grain arrays of different lengths");
    std::vector<char> seen(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      require_state(std::size_t(id[i]) < n && !seen[std::size_t(id[i])], "grain ids are not a permutation");
      seen[std::size_t(id[i])] = 1;
      require_state(radius[i] > 0 && radius[i] < 10 && mass[i] > 0 && std::isfinite(mass[i]),
                    "a grain radius or mass out of range");
      require_state(std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(vx[i]) && std::isfinite(vy[i]),
                    "a grain position or velocity is not finite");
    }
  }

  /// Reorder all arrays so that new index k holds old grain order[k].
  void permute(const std::vector<std::uint32_t>& order);
};

/// Reorder a per-grain array: new index k holds old element order[k].
template <class V>
void permute_by(V& v, const std::vector<std::uint32_t>& order) {
  V old = v;
  for (std::size_t k = 0; k < order.size(); ++k) v[k] = old[order[k]];
}

inline void Grains::permute(const std::vector<std::uint32_t>& order) {
  for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inv_mass,
                  &inv_inertia})
    permute_by(*v, order);
  permute_by(image_y, order);
  permute_by(id, order);
}

}  // namespace nlgran::dem

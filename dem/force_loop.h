#pragma once
// The hot loop: contact forces over a range of neighbour-list rows, for any boundary policy.
//
// For each listed pair (i, j) it takes the minimum-image separation from the boundary policy,
// skips pairs apart (and clears their history), then evaluates the law's force (contact_law.h)
// and adds F to i, -F to j, torques -a F_t to both, and the contact stress sums
// sum F_a l_b with l = x_i - x_j (compression positive: divide by the area).
// kRecord = true also stores every contact (for the strip profiles); it is a compile-time switch
// so that ordinary steps pay nothing for it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_force.h"
#include "dem/grains.h"
#include "dem/neighbor_list.h"

namespace nlgran::dem {

/// One contact: grains, force on i and branch vector l = x_i - x_j (minimum image).
struct ContactRecord {
  std::uint32_t i, j;
  double fx, fy, lx, ly;
};

/// Per-thread force accumulators: force and torque arrays (size N, zeroed by the caller) and
/// the sums of the pass.
struct ForceBuffer {
  double* fx = nullptr;
  double* fy = nullptr;
  double* torque = nullptr;
  double stress_xx = 0, stress_xy = 0, stress_yy = 0;  ///< sums of F_a l_b (not divided by area)
  std::size_t contacts = 0;
  double max_overlap = 0;
  std::vector<ContactRecord> records;

  void reset_sums() {
    stress_xx = stress_xy = stress_yy = 0;
    contacts = 0;
    max_overlap = 0;
    records.clear();
  }
};

/// `vx_end`, `vy_end`: velocities predicted at the end of the step (v_half + dt/2 F_old/m), used
/// for the dashpot so that it acts on v(t + dt) as velocity Verlet requires; the tangential spring
/// grows with the half-step velocity, which is the exact displacement rate over the step.
template <class Boundary, bool kRecord, class Law>
void accumulate_contact_forces(const Grains& g, NeighborList& list, const Boundary& box_in,
                               const Law& law_in, double dt, std::size_t row_begin,
                               std::size_t row_end, ForceBuffer& out,
                               const double* __restrict vx_end, const double* __restrict vy_end) {
  const double* __restrict x = g.x.data();
  const double* __restrict y = g.y.data();
  const double* __restrict vx = g.vx.data();
  const double* __restrict vy = g.vy.data();
  const double* __restrict omega = g.omega.data();
  const double* __restrict radius = g.radius.data();
  const double* __restrict inv_mass = g.inv_mass.data();
  double* __restrict fx = out.fx;
  double* __restrict fy = out.fy;
  double* __restrict torque = out.torque;
  const std::uint32_t* __restrict row_start = list.row_start.data();
  const std::uint32_t* __restrict partner = list.partner.data();
  double* __restrict history = list.tangential_displacement.data();
  std::uint8_t* __restrict touching = list.touching.data();

  // local copies: no store in the loop can change them, so their fields stay in registers (and
  // the box's 1 / L is computed once)
  const Boundary box = box_in;
  const Law law = law_in;
  double sxx = 0, sxy = 0, syy = 0, max_overlap = 0;
  std::size_t contacts = 0;
  for (std::size_t i = row_begin; i < row_end; ++i) {
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], ai = radius[i], inv_mi = inv_mass[i];
    const double vxi_end = vx_end[i], vyi_end = vy_end[i];
    const double spin_i = ai * omega[i];
    double fxi = 0, fyi = 0, ti = 0;
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      double dx = xi - x[j], dy = yi - y[j], dvx = 0;
      box.minimum_image(dx, dy, dvx);  // dvx: the image velocity shift
      const double r2 = dx * dx + dy * dy;
      const double reach = ai + radius[j];
      if (r2 >= reach * reach) {
        history[k] = 0.0;
        touching[k] = 0;
        continue;
      }
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double nx = dx * inv_r, ny = dy * inv_r;
      const double overlap = reach - r;
      const double dvx_half = vxi - vx[j] + dvx, dvy_half = vyi - vy[j];
      const double vn = (vxi_end - vx_end[j] + dvx) * nx + (vyi_end - vy_end[j]) * ny;
      const double vt = -dvx_half * ny + dvy_half * nx - (spin_i + radius[j] * omega[j]);
      const double weight = touching[k] ? 1.0 : law.first_step_weight(overlap, vn, dt);
      touching[k] = 1;
      const ContactForce f = law.force(overlap, vn, vt, 1.0 / (inv_mi + inv_mass[j]), ai * radius[j] / reach, dt,
                                       history[k], weight);
      const double Fx = f.normal * nx - f.tangential * ny;
      const double Fy = f.normal * ny + f.tangential * nx;
      fxi += Fx;
      fyi += Fy;
      ti -= ai * f.tangential;
      fx[j] -= Fx;
      fy[j] -= Fy;
      torque[j] -= radius[j] * f.tangential;
      sxx += Fx * dx;
      sxy += Fx * dy;
      syy += Fy * dy;
      ++contacts;
      max_overlap = overlap > max_overlap ? overlap : max_overlap;
      if constexpr (kRecord) out.records.push_back({std::uint32_t(i), j, Fx, Fy, dx, dy});
    }
    fx[i] += fxi;
    fy[i] += fyi;
    torque[i] += ti;
  }
  out.stress_xx += sxx;
  out.stress_xy += sxy;
  out.stress_yy += syy;
  out.contacts += contacts;
  out.max_overlap = max_overlap > out.max_overlap ? max_overlap : out.max_overlap;
}

}  // namespace nlgran::dem

#pragma once
// The hot loop: contact forces over a range of neighbour-list rows, for any boundary policy.
//
// For each listed pair (i, j) it takes the minimum-image separation from the boundary policy,
// skips pairs apart (and clears their history), then evaluates the law's force (contact_law.h)
// and adds F to i, -F to j, torques -a F_t to both, and the contact stress sums
// sum F_a l_b with l = x_i - x_j (compression positive: divide by the area).
//
// Two loops that give bit for bit the same forces (the same operations on every pair, the sums
// added in the same order: rows in order, pairs in list order, a row's own sum added to its grain
// after the rows before it have added theirs):
// - by row: one pass; a branch skips the pairs apart. About half the listed pairs touch, in a
//   pattern that changes little from step to step: a branch predictor learns it when the system
//   is small (a few thousand grains on the machine of docs/performance.md) and then this loop is
//   the faster one;
// - by block: two passes over each block of kForceBlockRows rows, with no branch that depends on a pair:
//   the first tests every listed pair and writes the touching ones to a scratch list (always
//   written, the count grows by the test's 0 or 1), the second computes their forces. Faster
//   once the pattern is too long to be learned (57.8k grains: +65%).
// KernelChoice times both after every list build and keeps the faster (by block first, then by
// row while the predictor learns).
// kRecord = true also stores every contact (for the strip profiles); it is a compile-time switch
// so that ordinary steps pay nothing for it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "dem/contact_force.h"
#include "dem/grains.h"
#include "dem/neighbor_list.h"

namespace nlgran::dem {

/// Rows per block of the force pass (its scratch and row sums are sized by it). No result depends
/// on it (a row's partners are later grains, so no later row of a block adds to a grain whose row
/// sum waits for the block's end). 128 rather than 64: one thread, old and new alternated, 1.04e6
/// grains +1.9-4.0% (three rounds), 57.8k +0.7-2.7% (two), 3.6k unchanged (by row runs there); 256
/// ran as 64 did at 1.04e6 (docs/performance-log.md).
constexpr std::size_t kForceBlockRows = 128;

/// One contact: grains, force on i and branch vector l = x_i - x_j (minimum image).
struct ContactRecord {
  std::uint32_t i, j;
  double fx, fy, lx, ly;
};

/// The force pass's two loops (see the top of this file).
enum class ForceKernel : int { by_row = 0, by_block = 1 };

/// Chooses the faster loop for one thread, after every list build (restart()). The first kTrials
/// passes run by block, timed (no branch to learn: at its speed from the first pass, but for the
/// caches the build has filled with other data: at 1.04e6 grains the first pass took 1.3-1.7x the
/// next ones, so the best pass counts); then by row, each pass timed, until one is no slower than
/// the best by block (by row is kept until the next build) or it gives up (by block is kept):
/// after kRowPasses passes, or from the kGiveUpPass-th pass on at a pass slower than kGiveUp
/// times by block's best. By row needs passes to get fast: the branch predictor learns the new
/// list's pattern, when it can. At 3.6k grains (one thread) a pass by row took 135-165 us just
/// after a build and 78-80 us from the 6th or 7th on, by block 88-94 us from the first; at 57.8k
/// by row stays about 1.8x by block, at 1.04e6 within 1-11%. (Timing the two loops alternately,
/// passes by block in between cost the by-row ones what the predictor had learned, and by block
/// was chosen after most builds at 3.6k, 6% slower there.) The choice changes no result.
struct KernelChoice {
  static constexpr int kTrials = 3, kRowPasses = 10, kGiveUpPass = 5;
  static constexpr double kGiveUp = 1.3;
  int pass = 0;
  bool decided = false;
  double block_best = std::numeric_limits<double>::infinity();
  ForceKernel chosen = ForceKernel::by_block;

  void restart() { pass = 0, decided = false, block_best = std::numeric_limits<double>::infinity(); }
  bool timing() const { return !decided; }
  ForceKernel next() const {
    if (decided) return chosen;
    return pass < kTrials ? ForceKernel::by_block : ForceKernel::by_row;
  }
  /// After each pass that next() chose; `s`: its time, if timing() was true.
  void done(ForceKernel k, double s) {
    if (decided) return;
    if (k == ForceKernel::by_block) {
      block_best = std::min(block_best, s);
    } else {
      const int row_pass = pass - kTrials + 1;
      if (s <= block_best) {
        chosen = ForceKernel::by_row, decided = true;
      } else if (row_pass >= kRowPasses || (row_pass >= kGiveUpPass && s > kGiveUp * block_best)) {
        chosen = ForceKernel::by_block, decided = true;
      }
    }
    ++pass;
  }
};

/// Per-thread force accumulators: force and torque arrays (size N, zeroed by the caller) and
/// the sums of the pass. On a team (kOuter), the forces on grains from `own_end` on (other
/// threads', which the half list's rows reach) go to the outer arrays instead, so that a thread
/// writes no line of another thread's grains.
struct ForceBuffer {
  double* fx = nullptr;
  double* fy = nullptr;
  double* torque = nullptr;
  double* outer_fx = nullptr;
  double* outer_fy = nullptr;
  double* outer_torque = nullptr;
  std::size_t own_end = std::numeric_limits<std::size_t>::max();
  double stress_xx = 0, stress_xy = 0, stress_yy = 0;  ///< sums of F_a l_b (not divided by area)
  std::size_t contacts = 0;
  double max_overlap = 0;
  std::vector<ContactRecord> records;
  std::vector<std::uint32_t> touching_pair;  ///< scratch of the force pass: touching pairs of a block
  std::vector<double> touching_separation;   ///< and their separations
  KernelChoice kernel;                       ///< which loop this thread runs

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
/// `pair_mass_term`: per listed pair, the law's mass_term of its effective mass 1 / (1/m_i + 1/m_j),
/// a constant of the pair the engine derives at each list build (a division and, for the linear
/// law, a square root less per touching pair and step).
template <class Boundary, bool kRecord, bool kOuter, class Law>
void accumulate_contact_forces(const Grains& g, NeighborList& list, const Boundary& box_in,
                               const Law& law_in, double dt, std::size_t row_begin,
                               std::size_t row_end, ForceBuffer& out,
                               const double* __restrict vx_end, const double* __restrict vy_end,
                               const double* __restrict pair_mass_term, ForceKernel kernel) {
  const double* __restrict x = g.x.data();
  const double* __restrict y = g.y.data();
  const double* __restrict vx = g.vx.data();
  const double* __restrict vy = g.vy.data();
  const double* __restrict omega = g.omega.data();
  const double* __restrict radius = g.radius.data();
  double* __restrict fx = out.fx;
  double* __restrict fy = out.fy;
  double* __restrict torque = out.torque;
  double* const outer_fx = out.outer_fx;
  double* const outer_fy = out.outer_fy;
  double* const outer_torque = out.outer_torque;
  const std::size_t own_end = out.own_end;
  const std::uint32_t* __restrict row_start = list.row_start.data();
  const std::uint32_t* __restrict partner = list.partner.data();
  const std::uint32_t* __restrict row_of = list.row_of.data();
  double* __restrict history = list.tangential_displacement.data();
  std::uint8_t* __restrict touching = list.touching.data();

  // local copies: no store in the loop can change them, so their fields stay in registers (and
  // the box's 1 / L is computed once)
  const Boundary box = box_in;
  const Law law = law_in;
  double sxx = 0, sxy = 0, syy = 0, max_overlap = 0;
  std::size_t contacts = 0;

  // The force of touching pair k = (i, j), separation (dx, dy) with image shift dvx of vx and
  // |l|^2 = r2; gi: what the pair reads of grain i (the by-row loop loads it once per row).
  // Adds -F to j and the pair's stress; returns F and F_t.
  struct Force {
    double x, y, tangential;
  };
  struct RowGrain {
    double vx, vy, vx_end, vy_end, radius, spin;  ///< spin = a_i omega_i
  };
  // masked: std::true_type in the by-block loop (the Coulomb cap without a branch)
  auto touching_pair = [&](auto masked, std::uint32_t k, std::uint32_t i, std::uint32_t j, double dx, double dy, double dvx,
                           double r2, const RowGrain& gi) -> Force {
    const double ai = gi.radius, reach = ai + radius[j];
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const double nx = dx * inv_r, ny = dy * inv_r;
    const double overlap = reach - r;
    const double dvx_half = gi.vx - vx[j] + dvx, dvy_half = gi.vy - vy[j];
    const double vn = (gi.vx_end - vx_end[j] + dvx) * nx + (gi.vy_end - vy_end[j]) * ny;
    const double vt = -dvx_half * ny + dvy_half * nx - (gi.spin + radius[j] * omega[j]);
    const double weight = touching[k] ? 1.0 : law.first_step_weight(overlap, vn, dt);
    touching[k] = 1;
    const ContactForce f = law.template force<decltype(masked)::value>(overlap, vn, vt, pair_mass_term[k],
                                                                       ai * radius[j] / reach, dt, history[k], weight);
    const double Fx = f.normal * nx - f.tangential * ny;
    const double Fy = f.normal * ny + f.tangential * nx;
    if constexpr (kOuter) {  // a select, no branch
      const bool outer = j >= own_end;
      double* px = outer ? outer_fx : fx;
      double* py = outer ? outer_fy : fy;
      double* pt = outer ? outer_torque : torque;
      px[j] -= Fx;
      py[j] -= Fy;
      pt[j] -= radius[j] * f.tangential;
    } else {
      fx[j] -= Fx;
      fy[j] -= Fy;
      torque[j] -= radius[j] * f.tangential;
    }
    sxx += Fx * dx;
    sxy += Fx * dy;
    syy += Fy * dy;
    ++contacts;
    max_overlap = overlap > max_overlap ? overlap : max_overlap;
    if constexpr (kRecord) out.records.push_back({i, j, Fx, Fy, dx, dy});
    return {Fx, Fy, f.tangential};
  };

  if (kernel == ForceKernel::by_row) {
    for (std::size_t i = row_begin; i < row_end; ++i) {
      const double xi = x[i], yi = y[i], ai = radius[i];
      const RowGrain gi{vx[i], vy[i], vx_end[i], vy_end[i], ai, ai * omega[i]};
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
        const Force f = touching_pair(std::false_type{}, k, std::uint32_t(i), j, dx, dy, dvx, r2, gi);
        fxi += f.x;
        fyi += f.y;
        ti -= ai * f.tangential;
      }
      fx[i] += fxi;
      fy[i] += fyi;
      torque[i] += ti;
    }
  } else {
    for (std::size_t b = row_begin; b < row_end; b += kForceBlockRows) {
      const std::size_t e = std::min(b + kForceBlockRows, row_end);
      const std::size_t k0 = row_start[b], k1 = row_start[e];
      if (out.touching_pair.size() < k1 - k0) {
        out.touching_pair.resize(k1 - k0);
        out.touching_separation.resize(4 * (k1 - k0));
      }
      std::uint32_t* __restrict pair = out.touching_pair.data();
      double* __restrict sep = out.touching_separation.data();  // dx, dy, image shift of vx, r^2

      // pass 1: which listed pairs touch; a pair apart loses its history (by a mask: a
      // conditional assignment compiles to a branch over the store)
      std::size_t m = 0;
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t i = row_of[k], j = partner[k];
        double dx = x[i] - x[j], dy = y[i] - y[j], dvx = 0;
        box.minimum_image(dx, dy, dvx);
        const double r2 = dx * dx + dy * dy;
        const double reach = radius[i] + radius[j];
        const bool touches = r2 < reach * reach;
        pair[m] = std::uint32_t(k);
        sep[4 * m] = dx, sep[4 * m + 1] = dy, sep[4 * m + 2] = dvx, sep[4 * m + 3] = r2;
        m += touches;
        history[k] = select_by_mask(touches, history[k], 0.0);
        touching[k] = std::uint8_t(touching[k] & (0u - unsigned(touches)));
      }

      // pass 2: the touching pairs; each row's own sum is kept in row_sum and added to its grain
      // after the block (only earlier rows add to a grain before its own row does)
      double row_sum[3 * kForceBlockRows], spin[kForceBlockRows];
      std::fill(row_sum, row_sum + 3 * (e - b), 0.0);
      for (std::size_t i = b; i < e; ++i) spin[i - b] = radius[i] * omega[i];  // rounded, as by row
      std::uint32_t last_row = std::uint32_t(-1);
      double fxi = 0, fyi = 0, ti = 0;
      for (std::size_t c = 0; c < m; ++c) {
        const std::uint32_t k = pair[c], i = row_of[k];
        const RowGrain gi{vx[i], vy[i], vx_end[i], vy_end[i], radius[i], spin[i - b]};
        const Force f = touching_pair(std::true_type{}, k, i, partner[k], sep[4 * c], sep[4 * c + 1], sep[4 * c + 2], sep[4 * c + 3], gi);
        const bool same_row = i == last_row;  // a row's first contact starts its sums from 0
        fxi = select_by_mask(same_row, fxi, 0.0) + f.x;
        fyi = select_by_mask(same_row, fyi, 0.0) + f.y;
        ti = select_by_mask(same_row, ti, 0.0) - radius[i] * f.tangential;
        last_row = i;
        double* sum = row_sum + 3 * (i - b);
        sum[0] = fxi, sum[1] = fyi, sum[2] = ti;
      }
      for (std::size_t i = b; i < e; ++i) {
        fx[i] += row_sum[3 * (i - b)];
        fy[i] += row_sum[3 * (i - b) + 1];
        torque[i] += row_sum[3 * (i - b) + 2];
      }
    }
  }
  out.stress_xx += sxx;
  out.stress_xy += sxy;
  out.stress_yy += syy;
  out.contacts += contacts;
  out.max_overlap = max_overlap > out.max_overlap ? max_overlap : out.max_overlap;
}

}  // namespace nlgran::dem

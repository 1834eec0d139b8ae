#pragma once
// The DEM engine: grains, a boundary policy, the contact law, a Verlet list, and velocity-Verlet
// integration of translation and rotation (kick dt/2 - drift dt - forces - kick dt/2; damping and
// the tangential spring use the half-step velocities). Second order in dt for smooth forces.
//
// Boundary is a compile-time policy (lees_edwards.h for PS, periodic_x_box.h for walled flows),
// and so is BodyForce (none for PS; uniform_body_force.h: gravity in PSG, the drive of PF). The
// engine knows no geometry beyond them: pressure control, walls, drives and measurements live in
// the geometries (dem/geometries/) and the one driver (dem/driver.h).
// Immobile grains (rough walls): the grains from `mobile_count` on have inverse mass and inertia
// 0, so the kicks leave their velocity alone and the drift moves them rigidly at the velocity
// the driver sets; their contacts use m_eff = m of the mobile grain (a rigid wall); they stay at
// the end of the arrays when grains are sorted, get no body force, count in no kinetic sum, and
// pairs of two immobile grains are not listed.
// Threads: one job of the engine's own team of threads per step (thread_team.h: drift | forces |
// reduction + kick, with spin waits between: team_progress.h), a second after a list rebuild,
// which is parallel on its own; one thread has no team. (An OpenMP region costs a futex system
// call at its start and end, which the team's spinning threads do not.) The list rows are split evenly by
// pairs, and each thread owns the grains of its rows in every pass (kicks, drift, the
// reduction), so that a grain's data stays in one core's cache. Each thread sums the forces on its
// own grains into the grains' arrays and those on later threads' grains (the half list reaches only
// later grains: the next rows, the walls, across the Lees-Edwards boundary) into a buffer of its
// own, so that no thread writes a line of another's grains in the force pass; the owner adds the
// buffers to its grains in thread order, so a run is reproducible for a given seed and thread
// count. (Thread 0 summed into the grains' arrays everywhere before, and every later thread
// added its whole buffer in the reduction: the same sums in the same order, bit for bit; the
// later thread's reduction touched all its grains' forces twice, and thread 0's force pass took
// lines of thread 1's arrays while thread 1 held them: the two-thread bench +10% at 899 grains,
// +1% at 3.6k on the idle machine, docs/performance-log.md.)
//
// Verlet-list rebuild: each grain accumulates its displacement relative to the streaming field
// u = shear_rate (y - H/2) e_x of the boundary (non-affine displacement; a crossing grain keeps it
// continuous). Two grains get closer than at the build by at most
//   min(2 max|d_na|, S) + shear_rate * reach * t + reach * |ln(H / H_build)|,  reach = 2 a_max + skin,
// S the diagonal of the box that holds every grain's d_na (no two d_na differ by more), so the
// list is rebuilt when that exceeds the skin. S is what a uniform translation does not change: a
// Poiseuille plug moving at v past walls at rest has 2 max|d| = 2 v t but S about v t (its list
// was rebuilt every 74-117 steps, with S every 105-164; test [list] checks the bound). S is
// computed where the boundary asks for it (Boundary::kSpreadBound: the walled flows), else
// infinite: plane shear's d_na have no common drift, and with S its bench rebuilt no less often.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <chrono>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "dem/contact_law.h"
#include "dem/force_loop.h"
#include "dem/grains.h"
#include "dem/neighbor_list.h"
#include "dem/team_progress.h"
#include "dem/thread_team.h"
#include "core/state_archive.h"

namespace nlgran::dem {

/// The BodyForce policy of PS: none (compiled out).
struct NoBodyForce {
  static constexpr bool enabled = false;
};

template <class Boundary, class BodyForce = NoBodyForce>
class Engine {
 public:
  Grains grains;
  Boundary box;
  BodyForce body_force;
  ContactLaw law;  ///< one of the laws of contact_law.h, chosen at run time, before initialise() (each list
                  ///< build derives the pairs' mass terms from it)
  NeighborList list;
  double dt = 1e-3;
  double skin = 0.25;
  int sort_every_rebuilds = 25;  ///< reorder grains by cell every this many rebuilds (0 = never)
  /// The force pass's loop (force_loop.h): empty = each thread times both after every list build
  /// and keeps the faster; set = that loop always (tests, benchmarks). No result depends on it.
  std::optional<ForceKernel> force_kernel;
  std::size_t mobile_count = SIZE_MAX;  ///< grains from here on are immobile (walls); see above

  // results of the last force pass
  double contact_stress_xx = 0, contact_stress_xy = 0, contact_stress_yy = 0;  ///< sums F_a l_b
  double kinetic_yy = 0;  ///< sum m v_y^2 after the last full kick
  std::size_t contacts = 0;
  double max_overlap = 0;
  std::vector<ContactRecord> records;  ///< filled by steps with kRecord

  std::int64_t rebuilds = 0;

  explicit Engine(int threads = 1) : threads_(std::max(1, threads)) {
    if (threads_ > 1) team_ = std::make_unique<ThreadTeam>(threads_);
  }

  int threads() const { return threads_; }
  double streaming_rate() const { return box.height > 0 ? box.shear_velocity / box.height : 0.0; }

  /// Call after setting grains, box, law: builds the list and the first forces.
  void initialise() {
    displacement_x_.assign(grains.size(), 0.0);
    displacement_y_.assign(grains.size(), 0.0);
    rebuild(false);
    prepare_buffers();
    forces_and_kick<false>(false);
  }

  /// One velocity-Verlet step. `y_scale` rescales all y (and must match the change of
  /// box.height made by the caller) affinely after the drift: the pressure control of PS.
  /// kRecord: keep the contacts of the new state in `records`.
  template <bool kRecord = false>
  void step(double y_scale = 1.0) {
    prepare_buffers();
    box.advance(dt);  // image shift at t + dt: grains that cross during the drift wrap with it
    const double since_build = time_since_build_ + dt;
    run_phases([&](int t) { kick_drift_part(t, y_scale); },
               [&](int t) {  // each thread decides once, and all alike, from the drift's maxima
                 double m2 = max_displacement2_;
                 for (double m : max_d2_) m2 = std::max(m2, m);
                 expired_[std::size_t(t)] = rebuild_needed(m2, displacement_spread(), since_build);
                 if (!expired_[std::size_t(t)]) forces_part<kRecord>(t);
               },
               [&](int t) {
                 if (!expired_[std::size_t(t)]) reduce_part(t, true);
               });
    const bool expired = expired_[0];
    for (double m : max_d2_) max_displacement2_ = std::max(max_displacement2_, m);
    time_since_build_ = since_build;
    if (expired) {
      rebuild(true);  // parallel inside
      forces_and_kick<kRecord>(true);
    } else {
      collect_sums<kRecord>();
    }
  }

  /// The complete state (checkpoints): the same sequence of steps follows bit for bit.
  template <class A>
  void state(A& a) {
    a.tag("engine");
    grains.state(a);
    a.io(box);
    a.io(body_force);
    archive_law(a, law);
    list.state(a);
    a.io(dt), a.io(skin), a.io(sort_every_rebuilds), a.io(mobile_count);
    a.io(contact_stress_xx), a.io(contact_stress_xy), a.io(contact_stress_yy), a.io(kinetic_yy);
    a.io(contacts), a.io(max_overlap), a.io(rebuilds);
    a.io(vx_end_), a.io(vy_end_), a.io(row_bounds_), a.io(displacement_x_), a.io(displacement_y_);
    a.io(max_displacement2_), a.io(time_since_build_), a.io(height_at_build_), a.io(a_max_);
    if constexpr (std::is_same_v<A, StateReader>) {  // derived again by the next step (after check_state)
      outer_.clear();
      pair_mass_term_.clear();
    }
  }

  /// After loading a checkpoint: grains, list and buffers consistent; the thread count's row split.
  void check_state() const {
    grains.check_state();
    const std::size_t n = grains.size();
    list.check_state(n);
    require_state(mobile_count == SIZE_MAX || mobile_count <= n, "the mobile grain count exceeds the grains");
    for (auto* v : {&vx_end_, &vy_end_, &displacement_x_, &displacement_y_})
      require_state(v->empty() || v->size() == n, "engine buffers do not match the grains");
    require_state(row_bounds_.size() == std::size_t(threads_) + 1, "the row split does not match the thread count");
    for (std::size_t t = 0; t < row_bounds_.size(); ++t)
      require_state(row_bounds_[t] <= n && (t == 0 || row_bounds_[t - 1] <= row_bounds_[t]), "the row split is out of range");
    require_state(row_bounds_.front() == 0 && row_bounds_.back() == n, "the row split does not cover the grains");
    require_state(dt > 0 && std::isfinite(dt) && skin > 0 && std::isfinite(skin), "dt or skin out of range");
  }

  /// Number of mobile grains (the others are wall grains at the end of the arrays).
  std::size_t mobile() const { return std::min(mobile_count, grains.size()); }

  /// Kinetic energy of the mobile grains, translational and rotational.
  double kinetic_energy() const {
    double e = 0;
    for (std::size_t i = 0; i < mobile(); ++i)
      e += 0.5 * grains.mass[i] * (grains.vx[i] * grains.vx[i] + grains.vy[i] * grains.vy[i]) +
           0.5 * grains.omega[i] * grains.omega[i] / grains.inv_inertia[i];
    return e;
  }

  /// Rebuild the list now (reordering the grains by cell every sort_every_rebuilds).
  void rebuild(bool allow_sort) {
    std::vector<std::uint32_t> order;
    // The first build has no cell order yet; sort at the second and then every sort_every_rebuilds.
    if (allow_sort && sort_every_rebuilds > 0 && rebuilds % sort_every_rebuilds == 1 % sort_every_rebuilds &&
        list.cell_order().size() == grains.size()) {
      order = list.cell_order();
      if (mobile() < grains.size()) {  // keep the immobile grains in place at the end
        std::size_t k = 0;
        for (std::uint32_t i : list.cell_order())
          if (i < mobile()) order[k++] = i;
        for (std::size_t i = mobile(); i < grains.size(); ++i) order[k++] = std::uint32_t(i);
      }
      grains.permute(order);
      for (auto* v : {&displacement_x_, &displacement_y_, &vx_end_, &vy_end_})
        if (v->size() == order.size()) permute_by(*v, order);
    }
    list.immobile_begin = mobile();
    list.build(grains.x, grains.y, grains.radius, box.images(), skin, order, team_.get());
    row_bounds_ = list.balanced_rows(threads_);
    find_reach();
    for (ForceBuffer& b : buffers_) b.kernel.restart();  // a new list: time both loops again
    std::fill(displacement_x_.begin(), displacement_x_.end(), 0.0);
    std::fill(displacement_y_.begin(), displacement_y_.end(), 0.0);
    time_since_build_ = 0;
    height_at_build_ = box.height;
    max_displacement2_ = 0;
    a_max_ = 0;
    for (double a : grains.radius) a_max_ = std::max(a_max_, a);
    derive_pair_mass_terms();
    ++rebuilds;
  }

 private:
  /// Every listed pair's mass term: the law's mass_term of the effective mass 1 / (1/m_i + 1/m_j)
  /// (for the linear law sqrt(m_eff)), the same operations the force pass did per touching pair
  /// and step before (bit for bit the same forces). Derived from the list and the grains' masses
  /// at each build, as the list is from their radii: a mass changes only before initialise().
  void derive_pair_mass_terms() {
    pair_mass_term_.resize(list.pairs());
    const double* inv_mass = grains.inv_mass.data();
    std::visit(
        [&](const auto& l) {
          for (std::size_t k = 0; k < list.pairs(); ++k)
            pair_mass_term_[k] = l.mass_term(1.0 / (inv_mass[list.row_of[k]] + inv_mass[list.partner[k]]));
        },
        law);
  }

  /// The grains thread t owns: those of its list rows.
  std::pair<std::size_t, std::size_t> own(int t) const { return {row_bounds_[std::size_t(t)], row_bounds_[std::size_t(t) + 1]}; }

  /// f(i) for i in [lo, hi), a pass of thread t over grains: thread 0 of a team backwards, every
  /// other thread forwards, so that no thread streams toward the next thread's grains. The
  /// hardware prefetcher runs ahead of a stream past its last grain; thread 0's, running forwards,
  /// pulled thread 1's first lines into its cache while thread 1 wrote them (the allocator's
  /// guards keep streams out of the neighbouring arrays). For passes whose results do not depend
  /// on the order, and the half kick's kinetic sum, whose last bits on a team differ from a
  /// forward sum's (one thread runs forwards, as before).
  template <class F>
  void for_own(int t, std::size_t lo, std::size_t hi, F&& f) const {
    if (t == 0 && threads_ > 1) {
      for (std::size_t i = hi; i-- > lo;) f(i);
    } else {
      for (std::size_t i = lo; i < hi; ++i) f(i);
    }
  }

  /// A range of grains [lo, hi).
  struct Span {
    std::size_t lo, hi;
  };

  /// A piece of a thread's grains that earlier threads' rows reach, and those threads in order.
  struct Inflow {
    Span span;
    std::vector<int> from;
  };

  /// reach[t]: the grains the rows of thread t write forces to (its own grains and their
  /// partners), as ascending disjoint spans; gaps of fewer than kSpanGap grains are closed. Its
  /// rows reach later grains only (half list), mostly just past its own, but also grains far
  /// away: the walls at the end of the arrays, across the Lees-Edwards boundary the top rows.
  /// From it outer_ and inflow_ (below).
  void find_reach() {
    constexpr std::size_t kSpanGap = 16;
    std::vector<std::vector<Span>> reach(static_cast<std::size_t>(threads_));
    std::vector<std::uint8_t> hit(grains.size(), 0);  // the grains t's rows reach, marked (cleared as read)
    for (int t = 0; t < threads_; ++t) {
      const auto [lo, hi] = own(t);
      for (std::uint32_t k = list.row_start[lo]; k < list.row_start[hi]; ++k) hit[list.partner[k]] = 1;
      std::vector<Span>& spans = reach[std::size_t(t)];
      if (hi > lo) spans.push_back({lo, hi});
      for (std::size_t j = lo; j < hit.size(); ++j) {  // ascending, as sorted partners; all come after lo (half list)
        if (!hit[j]) continue;
        hit[j] = 0;
        if (!spans.empty() && j < spans.back().hi + kSpanGap) {
          spans.back().hi = std::max<std::size_t>(spans.back().hi, j + 1);
        } else {
          spans.push_back({j, j + 1});
        }
      }
    }
    // outer_[t]: the part of reach[t] past t's own grains (other threads'); inflow_[t]: t's
    // grains cut where the outer spans of earlier threads begin and end, each piece with the
    // threads whose outer spans cover it, in thread order
    outer_.assign(std::size_t(threads_), {});
    inflow_.assign(std::size_t(threads_), {});
    for (int t = 0; t < threads_; ++t)
      for (const Span& r : reach[std::size_t(t)])
        if (r.hi > own(t).second) outer_[std::size_t(t)].push_back({std::max(r.lo, own(t).second), r.hi});
    for (int t = 1; t < threads_; ++t) {
      const auto [lo, hi] = own(t);
      std::vector<std::size_t> cuts;
      for (int u = 0; u < t; ++u)
        for (const Span& r : outer_[std::size_t(u)])
          if (r.lo < hi && r.hi > lo) cuts.push_back(std::max(r.lo, lo)), cuts.push_back(std::min(r.hi, hi));
      std::sort(cuts.begin(), cuts.end());
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
      for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        Inflow in{{cuts[c], cuts[c + 1]}, {}};
        for (int u = 0; u < t; ++u)
          for (const Span& r : outer_[std::size_t(u)])
            if (r.lo <= in.span.lo && in.span.hi <= r.hi) in.from.push_back(u);
        if (!in.from.empty()) inflow_[std::size_t(t)].push_back(std::move(in));
      }
    }
  }

  /// Contact forces of the current state, reduced over threads; then (kick) the second half kick.
  template <bool kRecord>
  void forces_and_kick(bool kick) {
    run_phases([&](int t) { forces_part<kRecord>(t); }, [&](int t) { reduce_part(t, kick); });
    collect_sums<kRecord>();
  }

  /// phase(t) for every part t = 0 .. threads-1, one phase after the other: every thread waits
  /// for all the others before each phase but the last, and before the last (the reduction) only
  /// for the earlier threads: a thread's rows reach only later grains (half list), so only
  /// earlier threads' forces reach its grains. One job of the team for all of them (thread_team.h),
  /// none for one thread.
  template <class... Phases>
  void run_phases(const Phases&... phases) {
    if (threads_ == 1) {
      (phases(0), ...);
      return;
    }
    constexpr int kLast = int(sizeof...(Phases));
    const std::uint64_t base = progress_.begin();
    team_->run([&](int t) {
      int k = 0;  // phases done
      auto wait_before = [&] {
        if (k == 0) return;
        const int until = k + 1 == kLast ? t : threads_;  // the last phase: earlier threads only
        for (int u = 0; u < until; ++u)
          if (u != t) progress_.wait(u, base, k);
      };
      ((wait_before(), phases(t), progress_.done(t, base, ++k)), ...);
    });
  }

  /// Size the per-thread buffers for the current grain count (a no-op once sized).
  void prepare_buffers() {
    const std::size_t n = grains.size();
    if (outer_.size() != std::size_t(threads_)) find_reach();
    if (list.row_of.size() != list.pairs()) list.index_rows();  // after a checkpoint's load
    if (pair_mass_term_.size() != list.pairs()) derive_pair_mass_terms();  // after a checkpoint's load
    if (vx_end_.size() == n && buffers_.size() == std::size_t(threads_)) return;
    buffers_.resize(std::size_t(threads_));
    outer_force_.assign(std::size_t(threads_ - 1) * 3, GrainArray<double>(n, 0.0));
    max_d2_.assign(std::size_t(threads_), 0.0);
    spread_.assign(std::size_t(threads_), {});
    expired_.assign(std::size_t(threads_), 0);
    kinetic_.assign(std::size_t(threads_), 0.0);
    vx_end_ = grains.vx, vy_end_ = grains.vy;
  }

  // The first half kick and the drift of a thread's grains. The arrays are read through restrict
  // pointers and the boundary's wrap selects instead of branching: +4.4-5% a step at 3.6k grains
  // (docs/performance-log.md). Compiled without contraction, every multiply-add written out
  // (mul_add) where GCC had contracted the loop of before, which read through the vectors: the same
  // roundings, the same trajectories bit for bit (the golden runs), whatever the compiler fuses.
  __attribute__((optimize("fp-contract=off"))) void kick_drift_part(int t, double y_scale) {
    const auto [lo, hi] = own(t);
    const double half = 0.5 * dt, h = dt, rate = streaming_rate(), centre = 0.5 * box.height;
    Grains& g = grains;
    double* __restrict x = g.x.data();
    double* __restrict y = g.y.data();
    double* __restrict vx = g.vx.data();
    double* __restrict vy = g.vy.data();
    double* __restrict omega = g.omega.data();
    const double* __restrict fx = g.fx.data();
    const double* __restrict fy = g.fy.data();
    const double* __restrict torque = g.torque.data();
    const double* __restrict inv_mass = g.inv_mass.data();
    const double* __restrict inv_inertia = g.inv_inertia.data();
    std::int32_t* __restrict image_y = g.image_y.data();
    double* __restrict vx_end = vx_end_.data();
    double* __restrict vy_end = vy_end_.data();
    double* __restrict moved_x = displacement_x_.data();
    double* __restrict moved_y = displacement_y_.data();
    const Boundary b = box;
    // grain i; returns its displacement since the list build
    auto drift = [&](std::size_t i) {
      const double ux = mul_add(half * fx[i], inv_mass[i], vx[i]), uy = mul_add(half * fy[i], inv_mass[i], vy[i]);
      omega[i] = mul_add(half * torque[i], inv_inertia[i], omega[i]);
      const double ex = moved_x[i] + mul_add(-rate, y[i] - centre, ux) * h, ey = moved_y[i] + uy * h;
      double xi = mul_add(ux, h, x[i]), yi = mul_add(uy, h, y[i]) * y_scale, wx = ux;
      image_y[i] += b.wrap(xi, yi, wx);
      x[i] = xi, y[i] = yi, vx[i] = wx, vy[i] = uy;
      vx_end[i] = mul_add(half * fx[i], inv_mass[i], wx);
      vy_end[i] = mul_add(half * fy[i], inv_mass[i], uy);
      moved_x[i] = ex, moved_y[i] = ey;
      return std::pair{ex, ey};
    };
    double m2 = 0;
    Spread s;
    for_own(t, lo, hi, [&](std::size_t i) {
      const auto [ex, ey] = drift(i);
      const double d2 = mul_add(ex, ex, ey * ey);
      m2 = m2 < d2 ? d2 : m2;
      if constexpr (Boundary::kSpreadBound) {
        s.x_lo = ex < s.x_lo ? ex : s.x_lo, s.x_hi = ex > s.x_hi ? ex : s.x_hi;
        s.y_lo = ey < s.y_lo ? ey : s.y_lo, s.y_hi = ey > s.y_hi ? ey : s.y_hi;
      }
    });
    max_d2_[std::size_t(t)] = m2;
    spread_[std::size_t(t)] = s;
  }

  /// The diagonal of the box that holds every grain's displacement since the build (over all
  /// threads' grains): no two grains' displacements differ by more. Infinite where the boundary
  /// does not ask for it (kSpreadBound).
  double displacement_spread() const {
    if constexpr (!Boundary::kSpreadBound) return std::numeric_limits<double>::infinity();
    Spread all;
    for (const Spread& s : spread_)
      all.x_lo = std::min(all.x_lo, s.x_lo), all.x_hi = std::max(all.x_hi, s.x_hi),
      all.y_lo = std::min(all.y_lo, s.y_lo), all.y_hi = std::max(all.y_hi, s.y_hi);
    if (!(all.x_hi >= all.x_lo && all.y_hi >= all.y_lo))  // no grains
      return std::numeric_limits<double>::infinity();
    return std::hypot(all.x_hi - all.x_lo, all.y_hi - all.y_lo);
  }

  /// Zero this thread's force arrays over the grains its rows reach, then add the contact forces
  /// of its rows.
  template <bool kRecord>
  void forces_part(int t) {
    ForceBuffer& buf = buffers_[std::size_t(t)];
    const auto [lo, hi] = own(t);
    buf.fx = grains.fx.data(), buf.fy = grains.fy.data(), buf.torque = grains.torque.data();
    for_own(t, lo, hi, [&](std::size_t i) { buf.fx[i] = buf.fy[i] = buf.torque[i] = 0; });
    buf.own_end = hi;
    if (t + 1 < threads_) {  // the last thread's rows reach only its own grains
      const std::size_t e = std::size_t(t) * 3;
      buf.outer_fx = outer_force_[e].data(), buf.outer_fy = outer_force_[e + 1].data(),
      buf.outer_torque = outer_force_[e + 2].data();
      for (const Span& r : outer_[std::size_t(t)])
        for_own(t, r.lo, r.hi, [&](std::size_t i) { buf.outer_fx[i] = buf.outer_fy[i] = buf.outer_torque[i] = 0; });
    }
    buf.reset_sums();
    const bool timed = !force_kernel && buf.kernel.timing();
    const ForceKernel kernel = force_kernel ? *force_kernel : buf.kernel.next();
    const auto start = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    std::visit(
        [&](const auto& law_) {
          if (threads_ == 1) {
            accumulate_contact_forces<Boundary, kRecord, false>(grains, list, box, law_, dt, lo, hi, buf, vx_end_.data(),
                                                                vy_end_.data(), pair_mass_term_.data(), kernel);
          } else {
            accumulate_contact_forces<Boundary, kRecord, true>(grains, list, box, law_, dt, lo, hi, buf, vx_end_.data(),
                                                               vy_end_.data(), pair_mass_term_.data(), kernel);
          }
        },
        law);
    if (!force_kernel)
      buf.kernel.done(kernel, timed ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() : 0.0);
  }

  /// Add what earlier threads' rows summed on this thread's grains (their outer buffers) to its
  /// own sums, in thread order, the own sum last (((f_0 + f_1) + ...) + f_t, as one buffer after
  /// the other); then (kick) the second half kick. A thread's rows reach only its own and later
  /// grains, so thread 0 adds nothing.
  void reduce_part(int t, bool kick) {
    const auto [lo, hi] = own(t);
    Grains& g = grains;
    for (const Inflow& in : inflow_[std::size_t(t)]) {  // ((f_0 + f_1) + ...) + this thread's own
      const std::size_t e0 = std::size_t(in.from[0]) * 3;
      for (std::size_t i = in.span.lo; i < in.span.hi; ++i) {
        double sx = outer_force_[e0][i], sy = outer_force_[e0 + 1][i], st = outer_force_[e0 + 2][i];
        for (std::size_t k = 1; k < in.from.size(); ++k) {
          const std::size_t e = std::size_t(in.from[k]) * 3;
          sx += outer_force_[e][i], sy += outer_force_[e + 1][i], st += outer_force_[e + 2][i];
        }
        g.fx[i] = sx + g.fx[i];
        g.fy[i] = sy + g.fy[i];
        g.torque[i] = st + g.torque[i];
      }
    }
    const std::size_t hi_mobile = std::min(hi, mobile());
    if constexpr (BodyForce::enabled)
      for_own(t, lo, hi_mobile, [&](std::size_t i) { body_force.add(g.mass[i], g.fx[i], g.fy[i]); });
    if (!kick) {
      kinetic_[std::size_t(t)] = 0;
      return;
    }
    const double half = 0.5 * dt;
    double k = 0;
    auto half_kick = [&](std::size_t i) {
      g.vx[i] += half * g.fx[i] * g.inv_mass[i];
      g.vy[i] += half * g.fy[i] * g.inv_mass[i];
      g.omega[i] += half * g.torque[i] * g.inv_inertia[i];
    };
    for (std::size_t i = std::max(lo, hi_mobile); i < hi; ++i) half_kick(i);  // walls: their velocity stays
    for_own(t, lo, hi_mobile, [&](std::size_t i) {
      half_kick(i);
      k += g.mass[i] * g.vy[i] * g.vy[i];
    });
    kinetic_[std::size_t(t)] = k;
  }

  template <bool kRecord>
  void collect_sums() {
    contact_stress_xx = contact_stress_xy = contact_stress_yy = 0;
    contacts = 0;
    max_overlap = 0;
    kinetic_yy = 0;
    if constexpr (kRecord) records.clear();
    for (std::size_t t = 0; t < buffers_.size(); ++t) {
      const ForceBuffer& b = buffers_[t];
      contact_stress_xx += b.stress_xx, contact_stress_xy += b.stress_xy, contact_stress_yy += b.stress_yy;
      contacts += b.contacts;
      max_overlap = std::max(max_overlap, b.max_overlap);
      kinetic_yy += kinetic_[t];
      if constexpr (kRecord) records.insert(records.end(), b.records.begin(), b.records.end());
    }
  }

  bool rebuild_needed(double max_displacement2, double spread, double time_since_build) const {
    const double reach = 2 * a_max_ + skin;
    const double drift = std::min(2 * std::sqrt(max_displacement2), spread) +
                         std::fabs(streaming_rate()) * reach * time_since_build +
                         reach * std::fabs(std::log(box.height / height_at_build_));
    return drift > skin;
  }

  int threads_;
  TeamProgress progress_{threads_};
  std::unique_ptr<ThreadTeam> team_;  ///< the threads of a team of two or more (none for one)
  std::vector<ForceBuffer> buffers_;
  /// fx, fy, torque of each thread but the last: what its rows add to later threads' grains
  std::vector<GrainArray<double>> outer_force_;
  std::vector<double> max_d2_, kinetic_;
  /// The range of the grains' displacements since the build, per thread (the drift's)
  struct Spread {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -std::numeric_limits<double>::infinity();
    double y_lo = std::numeric_limits<double>::infinity(), y_hi = -std::numeric_limits<double>::infinity();
  };
  std::vector<Spread> spread_;
  std::vector<char> expired_;  ///< each thread's decision this step: the list must be rebuilt
  GrainArray<double> vx_end_, vy_end_;  ///< velocities predicted at the end of the step (dashpot)
  std::vector<std::size_t> row_bounds_;
  /// per thread, the grains past its own that its rows reach, as spans (derived from the list and
  /// row_bounds_: find_reach)
  std::vector<std::vector<Span>> outer_;
  std::vector<std::vector<Inflow>> inflow_;  ///< per thread, what earlier threads add to its grains
  GrainArray<double> displacement_x_, displacement_y_;
  std::vector<double> pair_mass_term_;  ///< per listed pair (derive_pair_mass_terms; not state)
  double max_displacement2_ = 0, time_since_build_ = 0, height_at_build_ = 1, a_max_ = 0;
};

}  // namespace nlgran::dem

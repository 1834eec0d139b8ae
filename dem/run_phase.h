#pragma once
// What the driver (driver.h) uses around its stepping: the progress
// reporter, the measurement plan from a scene, the checkpoint offer, and the archive of an RNG.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>

#include "core/error.h"
#include "core/scene.h"
#include "core/state_archive.h"
#include "dem/checkpoint_hook.h"
#include "dem/flow_measurement.h"
#include "dem/run_progress.h"

namespace nlgran::dem {

/// Reports progress at most every 0.5 s (or when forced) with the rate since the last report.
class ProgressReporter {
 public:
  using Clock = std::chrono::steady_clock;
  ProgressReporter(const ProgressCallback& callback, std::int64_t steps_done)
      : callback_(callback), start_(Clock::now()), last_(start_), steps_at_last_(steps_done) {}

  void operator()(const char* phase, double done_fraction, bool force, std::int64_t steps_done,
                  double simulated_time, std::size_t grains) {
    if (!callback_) return;
    const double since = seconds(last_);
    if (!force && since < 0.5) return;
    RunProgress p;
    p.phase = phase;
    p.fraction = done_fraction;
    p.simulated_time = simulated_time;
    p.particle_steps_per_second = since > 0 ? double(grains) * double(steps_done - steps_at_last_) / since : 0;
    const double elapsed = seconds(start_);
    p.seconds_left = done_fraction > 0 ? elapsed * (1 - done_fraction) / done_fraction : 0;
    callback_(p);
    last_ = Clock::now();
    steps_at_last_ = steps_done;
  }
  /// Wall seconds since this run segment started.
  double elapsed() const { return seconds(start_); }

 private:
  static double seconds(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  const ProgressCallback& callback_;
  Clock::time_point start_, last_;
  std::int64_t steps_at_last_;
};

/// The measurement plan of a scene (strips, steps, MSD, caging, seed).
inline MeasurementPlan measurement_plan(const Scene& scene, int strips, std::int64_t steps, double dt, int blocks) {
  MeasurementPlan plan;
  plan.strips = strips;
  plan.length = scene.box.length;
  plan.steps = steps;
  plan.dt = dt;
  plan.msd_origins = scene.measure.msd_origins;
  plan.msd_lags = scene.measure.msd_lags;
  plan.caging_alpha = scene.measure.caging_alpha;
  plan.shear_rate_strips = scene.measure.shear_rate_strips;
  plan.seed = scene.seed;
  plan.blocks = blocks;
  return plan;
}

/// The measurement of a scene with its optional outputs switched on as the scene asks: `grains`
/// measured (flowing) grains of `all_grains` (trajectory frames hold all).
inline void start_measurement(std::optional<FlowMeasurement>& m, const Scene& scene, const MeasurementPlan& plan,
                              std::size_t grains, std::size_t all_grains) {
  m.emplace(plan);
  if (scene.measure.cage_events) m->enable_cage_events(grains, scene.measure.cage_radius);
  if (scene.measure.trajectory_every > 0) m->enable_trajectory(scene.measure.trajectory_every, all_grains);
}

/// Offer a checkpoint of `driver` (which has save(StateWriter&) and a member `elapsed_before`
/// passed by reference): the archived wall time includes this segment's `elapsed_now`. Throws
/// RunStopped when the hook asks to stop.
template <class Driver>
void offer_checkpoint(const Driver& driver, const CheckpointHook& hook, double& elapsed_before, double elapsed_now,
                      std::int64_t steps_done, double simulated_time) {
  if (!hook.due || !hook.due()) return;
  const double before = elapsed_before;
  elapsed_before = before + elapsed_now;
  StateWriter w;
  driver.save(w);
  elapsed_before = before;
  hook.write(w);
  if (hook.stop && hook.stop()) {
    std::ostringstream o;
    o << "stopped at t = " << simulated_time << " t_i (step " << steps_done << ")";
    throw RunStopped(o.str());
  }
}

/// The statistics of a finished run; `grains` flowing, `wall_grains` immobile (both stepped).
inline RunStats run_stats(std::int64_t steps, std::size_t grains, std::size_t wall_grains, double dt,
                          double simulated_time, std::int64_t measured_steps, double wall_seconds, int threads) {
  RunStats r;
  r.steps = steps;
  r.grains = std::int64_t(grains);
  r.wall_grains = std::int64_t(wall_grains);
  r.dt = dt;
  r.simulated_time = simulated_time;
  r.measured_time = double(measured_steps) * dt;
  r.wall_seconds = wall_seconds;
  r.threads = threads;
  r.particle_steps_per_second = wall_seconds > 0 ? double(grains + wall_grains) * double(steps) / wall_seconds : 0;
  return r;
}

/// After loading a checkpoint: the grain count and the phase counters fit the scene (`grains`
/// flowing grains; warm-up and measurement steps done; whether a measurement exists).
inline void check_run_counters(const Scene& scene, double dt, std::size_t grains, std::int64_t steps_done,
                               std::int64_t warm_done, std::int64_t meas_done, bool measuring) {
  const double expected = expected_grain_count(scene);
  require_state(double(grains) > 0.5 * expected && double(grains) < 1.5 * expected + 10,
                "its grain count does not fit the scene");
  const std::int64_t warm_steps = std::llround(scene.run.warmup / dt);
  const std::int64_t meas_steps = std::max<std::int64_t>(1, std::llround(scene.run.duration / dt));
  require_state(warm_done >= 0 && warm_done <= warm_steps && meas_done >= 0 && meas_done <= meas_steps &&
                    steps_done >= warm_done + meas_done,
                "its step counters do not fit the scene");
  require_state(!measuring || warm_done == warm_steps, "it measures before the warm-up ended");
}

/// An RNG in an archive (as its standard text form).
template <class A>
void archive_rng(A& a, std::mt19937_64& rng) {
  std::string text;
  if constexpr (std::is_same_v<A, StateWriter>) {
    std::ostringstream o;
    o << rng;
    text = o.str();
  }
  a.io(text);
  if constexpr (std::is_same_v<A, StateReader>) {
    std::istringstream i(text);
    i >> rng;
  }
}

/// An optional measurement in an archive.
template <class A>
void archive_measurement(A& a, std::optional<FlowMeasurement>& m) {
  bool measuring = m.has_value();
  a.io(measuring);
  if constexpr (std::is_same_v<A, StateReader>) {
    if (measuring) m.emplace(MeasurementPlan{});
    else m.reset();
  }
  if (measuring) m->state(a);
}

}  // namespace nlgran::dem

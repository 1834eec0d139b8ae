#pragma once
// The measurement phase shared by every geometry (docs/measurements.md): strip profiles sampled
// every ~0.1 t_i into 10 time blocks, the MSD per strip of origin on the fly, and at the end the
// diffusivity, caging and fit window of every strip (and, for PS, of the whole cell). The drivers
// (plane_shear, walled_flow) own the stepping and the frame; this class owns what is accumulated
// and how it becomes a RunData.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/run_data.h"
#include "dem/cage_tracker.h"
#include "dem/force_loop.h"
#include "dem/grains.h"
#include "dem/msd_recorder.h"
#include "dem/strip_profiles.h"

namespace nlgran::dem {

struct MeasurementPlan {
  int strips = 1;
  double length = 0;            ///< L, for strip areas
  std::int64_t steps = 1;       ///< steps measured
  double dt = 1e-3;
  int msd_origins = 100, msd_lags = 48;
  double caging_alpha = 0.5;
  int shear_rate_strips = 1;  ///< strips on each side of the shear-rate slope
  std::uint64_t seed = 1;
  int blocks = 10;
};

/// The MSD schedule of a measurement: its origins and lags, lags from 0.01 t_i (at least a step)
/// to half the measurement, every origin serving the lags up to a tenth of it (the trusted lags).
MsdSchedule msd_schedule(const MeasurementPlan& plan);

class FlowMeasurement {
 public:
  explicit FlowMeasurement(const MeasurementPlan& plan);

  /// Is step k (1..steps) a profile sample? The contacts of sampled steps must be recorded.
  bool is_sample(std::int64_t k) const { return k % sample_every_ == 0; }
  std::int64_t sample_every() const { return sample_every_; }
  /// Add the state after step k: grains [0, counted) and the contacts of that force pass;
  /// `y_origin`: the y the profiles are measured from (cage events and trajectories use it).
  void add_sample(std::int64_t k, const StripGrid& grid, const Grains& grains,
                  const std::vector<ContactRecord>& contacts, std::size_t counted, double y_origin = 0);

  /// Optional outputs: cage-escape events (rate per strip in the profiles) and trajectory frames
  /// every `every` t_i (rounded to whole sample intervals) of all `grains` (flowing and wall
  /// grains: complete configurations).
  void enable_cage_events(std::size_t grains, double cage_radius);
  void enable_trajectory(double every, std::size_t grains);

  /// Does the MSD need positions at step k (0..steps)?
  bool msd_due(std::int64_t k) const { return msd_.next_step() == k; }
  /// y (continuous in time) and strip of every measured grain, indexed by grain id.
  void add_msd(std::int64_t k, const std::vector<double>& y_by_id, const std::vector<int>& strip_by_id);

  /// Profiles over `mean_grid`, MSD table, per-strip diffusivity, caging, fit window, and (PS,
  /// `bulk`) the whole-cell values with the bulk diffusivity. `max_displacement(strip)`: the
  /// largest MSD displacement a diffusive fit may use (walled: well below the wall distance).
  void finish(RunData& data, const StripGrid& mean_grid, std::optional<double> velocity_jump, bool bulk,
              const std::vector<double>& max_displacement, std::vector<std::string>& warnings) const;

  /// After loading a checkpoint: the plan of the scene (strips, steps) and every part in range
  /// for `grains` measured grains.
  void check_state(const MeasurementPlan& scene_plan, std::size_t grains) const {
    require_state(plan_.strips == scene_plan.strips && plan_.steps == scene_plan.steps &&
                      plan_.blocks == scene_plan.blocks && plan_.msd_origins == scene_plan.msd_origins,
                  "the measurement plan differs from the scene's");
    require_state(sample_every_ >= 1, "the sampling interval is out of range");
    profiles_.check_state(plan_.strips, plan_.blocks, grains);
    msd_.check_state(plan_.strips, grains);
    if (cage_events_) cages_.check_state(plan_.strips, grains);
    if (trajectory_every_ > 0) {
      require_state(trajectory_grains_ >= std::int64_t(grains), "trajectory frames do not match the grains");
      const std::size_t cells = trajectory_t_.size() * std::size_t(trajectory_grains_);
      for (const auto* v : {&trajectory_x_, &trajectory_y_, &trajectory_vx_, &trajectory_vy_, &trajectory_omega_})
        require_state(v->size() == cells, "trajectory frames do not match their times");
      require_state(trajectory_height_.size() == trajectory_t_.size() &&
                        (trajectory_diameter_.empty() || trajectory_diameter_.size() == std::size_t(trajectory_grains_)) &&
                        trajectory_kind_.size() == trajectory_diameter_.size(),
                    "trajectory frames do not match their times");
    }
  }

  template <class A>
  void state(A& a) {
    a.tag("flow_measurement");
    a.io(plan_), a.io(sample_every_);
    profiles_.state(a);
    msd_.state(a);
    a.io(cage_events_);
    cages_.state(a);
    a.io(trajectory_every_), a.io(trajectory_grains_), a.io(trajectory_t_), a.io(trajectory_x_), a.io(trajectory_y_);
    a.io(trajectory_vx_), a.io(trajectory_vy_), a.io(trajectory_omega_), a.io(trajectory_height_);
    a.io(trajectory_diameter_), a.io(trajectory_kind_);
  }

 private:
  void record_frame(double t, const StripGrid& grid, const Grains& grains, std::size_t counted, double y_origin);

  MeasurementPlan plan_;
  std::int64_t sample_every_ = 1;
  StripProfiles profiles_;
  std::mt19937_64 rng_;
  MsdRecorder msd_;
  bool cage_events_ = false;
  CageTracker cages_;
  std::int64_t trajectory_every_ = 0;  ///< in samples; 0 = off
  std::int64_t trajectory_grains_ = 0;
  std::vector<double> trajectory_t_, trajectory_x_, trajectory_y_, trajectory_vx_, trajectory_vy_, trajectory_omega_;
  std::vector<double> trajectory_height_, trajectory_diameter_;
  std::vector<std::int8_t> trajectory_kind_;
};

}  // namespace nlgran::dem

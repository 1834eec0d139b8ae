#pragma once
// Bi-periodic plane shear (PS, DESIGN 1.2): Lees-Edwards boundaries at shear rate = I (t_i = 1),
// box height under normal-stress control so that <sigma_yy> = P_w = 1.
//
// Pressure control (affine): dH/dt = H (sigma_yy - P_w) / (E tau_p), sigma_yy the instantaneous
// contact + kinetic stress, E = stiffness; positions rescaled with H. It has no steady bias: H is
// bounded, so the time average of sigma_yy - P_w vanishes. tau_p = 1 t_i in shear, 0.2 t_i in the
// compaction; the relative change of H per step is capped at 1e-4.
// Phases: loose packing at box.packing_fraction -> compaction under P_w without shear (until the
// pressure has stayed within 2% of P_w for 10 t_i, at most 400 t_i) -> shear warm-up (affine
// velocity profile imposed at its start) -> measurement (strip profiles every sample_interval,
// MSD on the fly, series).
#include <cstdint>
#include <map>
#include <functional>
#include <optional>
#include <random>

#include "core/run_data.h"
#include "core/scene.h"
#include "dem/checkpoint_hook.h"
#include "dem/engine.h"
#include "dem/flow_measurement.h"
#include "dem/lees_edwards.h"
#include "dem/run_progress.h"

namespace nlgran::dem {

class PlaneShear {
 public:
  PlaneShear(const Scene& scene, int threads);

  /// Packing and compaction; then run() or the benchmark's shear_steps().
  /// `stop`: asked between sweeps of the packing and every 256 steps of the compaction; when
  /// true, throws RunStopped (nothing to resume: no checkpoint before the compaction ends).
  void prepare(const std::function<bool()>& stop = {});
  /// The whole run: prepare (if not done), warm-up, measurement. Returns the measurements.
  /// Offers checkpoints to `hook` after the compaction (throws RunStopped when it asks to stop).
  RunData run(const ProgressCallback& progress = {}, const CheckpointHook& hook = {});

  /// The complete state, for an exact resume (same scene, same thread count).
  void save(StateWriter& w) const;
  void load(StateReader& r);

  /// Sheared steps under pressure control, measuring nothing (benchmarks).
  void shear_steps(std::int64_t steps);
  void start_shear();

  const Engine<LeesEdwardsBox>& engine() const { return engine_; }
  double dt() const { return engine_.dt; }
  double shear_rate() const { return shear_rate_; }
  /// Instantaneous sigma_yy (contact + kinetic) of the last step.
  double normal_stress() const;

 private:
  template <class A>
  void state(A& a);
  double pressure_scale(double tau) const;
  /// One engine step with the pressure control; `record`: keep the contacts for a sample.
  void pressure_controlled_step(bool record);

  Scene scene_;
  Engine<LeesEdwardsBox> engine_;
  std::mt19937_64 rng_;
  double shear_rate_;
  bool prepared_ = false, shearing_ = false;
  std::int64_t steps_done_ = 0;
  std::vector<std::string> warnings_;
  // where the run is (checkpointed with the rest)
  std::int64_t warm_done_ = 0, meas_done_ = 0;
  double msd_reference_height_ = 0;  ///< MSD frame: cell height at the start of the measurement
  std::optional<FlowMeasurement> measurement_;
  std::map<std::string, std::vector<double>> series_;
  double height_sum_ = 0;
  std::int64_t height_samples_ = 0;
  double elapsed_before_ = 0;
};

}  // namespace nlgran::dem

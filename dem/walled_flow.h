#pragma once
// The walled flows (DESIGN 1.2): plane shear with gravity (PSG) and Poiseuille flow (PF),
// periodic in x between two rough walls (rough_wall.h) of immobile grains moving as rigid bodies.
//   PSG: bottom wall fixed; top wall at v_w in x, pressure-controlled in y; gravity -G on
//        flowing grains.
//   PF:  both walls fixed in x and pressure-controlled in y; body force +G in x.
// A pressure-controlled wall follows M y'' = F_y(grains on it) -+ P_w L (velocity Verlet with the
// grains), M the total mass of its grains. y = 0 is the bottom wall line at the start of the
// drive; profiles are in strips of bin_width above the bottom wall line (PF: the moving line).
// Phases: loose packing (packing_fraction of L x H, so H is the mean wall distance to within a
// grain or so), compaction under P_w (PF without its drive), warm-up, measurement.
// Guards: NaN/inf, a grain through a wall, walls meeting, overlap > 0.1 d: SimulationError with
// the step, the grain and what happened.
#include <cstdint>
#include <map>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/run_data.h"
#include "core/scene.h"
#include "dem/checkpoint_hook.h"
#include "dem/engine.h"
#include "dem/flow_measurement.h"
#include "dem/periodic_x_box.h"
#include "dem/run_progress.h"
#include "dem/uniform_body_force.h"

namespace nlgran::dem {

class WalledFlow {
 public:
  using FlowEngine = Engine<PeriodicXBox, UniformBodyForce>;

  WalledFlow(const Scene& scene, int threads);

  /// Packing, walls and compaction under P_w.
  /// `stop`: asked between sweeps of the packing and every 256 steps of the compaction; when
  /// true, throws RunStopped (nothing to resume: no checkpoint before the compaction ends).
  void prepare(const std::function<bool()>& stop = {});
  /// The whole run: prepare (if not done), warm-up, measurement. Offers checkpoints to `hook`
  /// after the compaction (throws RunStopped when the hook asks to stop).
  RunData run(const ProgressCallback& progress = {}, const CheckpointHook& hook = {});

  /// The complete state, for an exact resume: load into a driver built from the same scene with
  /// the same thread count, then run() continues where the checkpoint was taken.
  void save(StateWriter& w) const;
  void load(StateReader& r);

  const FlowEngine& engine() const { return engine_; }
  std::size_t flowing_grains() const { return flowing_; }
  std::size_t wall_grains() const { return bottom_.count + top_.count; }
  double separation() const { return top_.line - bottom_.line; }
  double dt() const { return engine_.dt; }

 private:
  struct Wall {
    std::size_t first = 0, count = 0;
    double line = 0;  ///< y of its grains' centres
    double vx = 0, vy = 0;
    double mass = 0;
    bool pressure_controlled = false;
    double external_force = 0;  ///< P_w L pushing on the flow: -L (top), +L (bottom)
    double fx = 0, fy = 0;      ///< contact force of the flowing grains, last force pass
  };
  void half_kick_walls();
  void set_wall_velocities();
  void sum_wall_forces();
  void start_drive();
  void step(bool record);
  void check_guards() const;

  template <class A>
  void state(A& a);

  Scene scene_;
  FlowEngine engine_;
  std::mt19937_64 rng_;
  Wall bottom_, top_;
  std::size_t flowing_ = 0;
  double wall_radius_max_ = 1;
  bool prepared_ = false, driving_ = false;
  std::int64_t steps_done_ = 0;
  std::vector<std::string> warnings_;
  // where the run is (checkpointed with the rest)
  std::int64_t warm_done_ = 0, meas_done_ = 0;
  double msd_reference_separation_ = 0;  ///< MSD frame: wall separation at the start of the measurement
  std::optional<FlowMeasurement> measurement_;
  int strips_ = 0;
  std::map<std::string, std::vector<double>> series_;
  double separation_sum_ = 0;
  std::int64_t samples_ = 0;
  double elapsed_before_ = 0;  ///< wall seconds of the run's earlier segments (before a resume)
};

}  // namespace nlgran::dem

#pragma once
// A DEM run of one scene, whatever its geometry: what `nlgran run`, the tests and the benchmarks
// hold. make_simulation picks the geometry's driver (dem/driver.h) from the scene; each geometry
// is one file under dem/geometries/ and one row of the table in dem/geometries/registry.cpp.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "core/run_data.h"
#include "core/scene.h"
#include "core/state_archive.h"
#include "dem/checkpoint_hook.h"
#include "dem/configuration.h"
#include "dem/force_loop.h"
#include "dem/grains.h"
#include "dem/run_progress.h"

namespace nlgran::dem {

/// Counters of the engine, for benchmarks and tests.
struct EngineCounters {
  std::size_t grains = 0;         ///< every grain stepped (flowing and wall grains)
  std::size_t flowing = 0;        ///< grains that move under forces (the measured ones)
  std::int64_t rebuilds = 0;      ///< neighbour-list builds so far
  std::size_t contacts = 0;       ///< contacts of the last force pass
  double dt = 0;
};

/// One state of the flow computed outside nlgran's engine (a LAMMPS dump frame), for replay():
/// every grain by its place in the configuration given to start_from, and the touching pairs.
struct Frame {
  std::int64_t step = 0;   ///< measurement step (0: the start of the measurement)
  double box_height = 0;   ///< PS: the cell height; other geometries: unused
  std::vector<double> x, y, vx, vy, omega;
  std::vector<std::int32_t> image_y;     ///< PS: periodic images crossed in y (else 0)
  std::vector<ContactRecord> contacts;   ///< i, j: configuration places; force on i; branch x_i - x_j
};
/// Fills the next frame; false when there is none.
using FrameSource = std::function<bool(Frame&)>;

class Simulation {
 public:
  virtual ~Simulation() = default;

  /// Packing and compaction (nothing when done). `stop`: asked between sweeps of the packing and
  /// every 256 steps of the compaction; when true, throws RunStopped (no checkpoint exists yet).
  virtual void prepare(const std::function<bool()>& stop = {}) = 0;
  /// Instead of prepare(): start from a given configuration (run.initial, the LAMMPS bridge),
  /// its box length the scene's. Velocities stay as given (the drive's affine start profile is
  /// not added). Throws InputError naming c.source when it does not fit the geometry.
  virtual void start_from(const Configuration& c) = 0;
  /// The measurement of run() on frames computed elsewhere, after start_from (nothing is
  /// stepped): frames at exactly the steps frame_steps() lists, in order. The run file's stats
  /// report `wall_seconds` and `processes` of the engine that made the frames. Throws InputError
  /// on a frame at another step, of another size, or missing.
  virtual RunData replay(const FrameSource& next, double wall_seconds, int processes) = 0;
  /// The measurement steps (0 .. duration / dt) at which the measurement samples the profiles or
  /// the MSD, and 0 (the start): where replay needs frames.
  virtual std::vector<std::int64_t> frame_steps() const = 0;
  /// The whole run: prepare (if not done), warm-up, measurement. Offers checkpoints to `hook`
  /// after the compaction (throws RunStopped when the hook asks to stop). The driver's state is
  /// left as it was at the end of the measurement, so save() after run() resumes to the same data.
  virtual RunData run(const ProgressCallback& progress = {}, const CheckpointHook& hook = {}) = 0;

  /// The complete state, for an exact resume: load into a simulation made from the same scene
  /// with the same thread count; run() then continues where the state was saved.
  virtual void save(StateWriter& w) const = 0;
  virtual void load(StateReader& r) = 0;

  /// Driven steps that measure nothing (prepares and starts the drive first): benchmarks, tests.
  virtual void drive_steps(std::int64_t steps) = 0;
  virtual const Grains& grains() const = 0;
  virtual EngineCounters counters() const = 0;
  /// The force pass's loop (force_loop.h): empty (the default) = timed after every list build,
  /// the faster kept; set = that loop always (benchmarks). No result depends on it.
  virtual void set_force_loop(std::optional<ForceKernel> kernel) = 0;
  /// The normal stress the geometry controls (PS: the cell's sigma_yy; walled: the top wall's
  /// normal stress), in P_w, of the last step.
  virtual double control_stress() const = 0;
  /// The size across the flow (PS: the cell height; walled: the wall separation), in d.
  virtual double extent() const = 0;
};

/// The driver of the scene's geometry. Throws InputError for a geometry without a driver.
std::unique_ptr<Simulation> make_simulation(const Scene& scene, int threads);

}  // namespace nlgran::dem

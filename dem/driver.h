#pragma once
// The one driver of every geometry: the phases of a run written once.
//   packing and build (the geometry's) -> compaction under P_w without the drive (until the
//   controlled normal stress has stayed within 2% of P_w in window means over 1 t_i for 10 t_i,
//   at least the geometry's minimum, at most 400 t_i; stepped at 0.08 of the collision time, or
//   the run's dt if larger) -> start of the drive -> warm-up ->
//   measurement (strip profiles and contacts every sample, the MSD on the fly, the series) ->
//   results. Checkpoints are offered every 256 steps after the compaction; progress is reported
//   at most every 0.5 s; the guards run after every step.
//
// A geometry G (one file under dem/geometries/) supplies what differs between flows:
//   using EngineType = Engine<Boundary, BodyForce>;  static constexpr const char* kTag;
//   explicit G(const Scene&);
//   void build(EngineType&, std::mt19937_64&, const std::function<bool()>& stop);
//       grains, walls, box and body force; the driver then calls engine.initialise()
//   void initialised(EngineType&);              after the first force pass
//   static constexpr int kMinCompactionWindows; static constexpr const char* kCompactionStress;
//   double control_stress(const EngineType&) const;   the normal stress held at P_w
//   void start_drive(EngineType&, bool start_profile);  start_profile: impose the affine
//       velocity profile of the drive (not on a configuration given to start_from)
//   void adopt(EngineType&, const Configuration&);  grains, walls and box from a configuration
//       (instead of build); throws InputError naming the configuration when it does not fit
//   void observed(EngineType&, double box_height);  after a state set from outside (replay):
//       what the geometry derives from the grains and forces (wall lines and loads; PS height)
//   double before_step(EngineType&);            per-step control; returns the affine y scale
//   void after_step(EngineType&);
//   void check_guards(const EngineType&, const GuardContext&) const;  throws SimulationError
//       (the driver checks the velocities for NaN/inf and the overlap; the geometry the rest)
//   std::size_t measured(const EngineType&) const;   flowing grains [0, measured)
//   double extent(const EngineType&) const;      size across the flow (cell height, wall gap)
//   int strips(const EngineType&) const;         strips of the profiles, at the measurement start
//   StripGrid sample_grid(const EngineType&, int strips) const;  double sample_origin(...) const;
//   void msd_frame(const EngineType&, double scale, int strips, std::vector<double>& y_by_id,
//                  std::vector<int>& strip_by_id) const;  scale: reference over current extent
//   void add_series(const EngineType&, Series&) const;  static const char* const kSteadiness[];
//   MeasurementEnd measurement_end(double mean_extent, int strips) const;
//   template <class A> void state(A&);  void check_state(const EngineType&, const Scene&) const;
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scene.h"
#include "dem/configuration.h"
#include "dem/flow_measurement.h"
#include "dem/contact_law.h"
#include "dem/run_phase.h"
#include "dem/simulation.h"
#include "dem/steadiness.h"

namespace nlgran::dem {

using Series = std::map<std::string, std::vector<double>>;

/// What a geometry passes to FlowMeasurement::finish.
struct MeasurementEnd {
  StripGrid grid;                         ///< strips over the mean extent, y from 0
  std::optional<double> velocity_jump;    ///< PS: the Lees-Edwards velocity jump
  bool bulk = false;                      ///< whole-cell values (PS)
  std::vector<double> max_displacement;   ///< per strip, for the diffusive fit (empty: none)
};

/// The end of a non-periodic flow's measurement: strips of `width` from y = 0 over `strips`,
/// and the diffusive fits limited to 0.3 of the distance to the nearer of y = 0 and `extent`
/// (at least 0.3 width): the MSD of a strip near a wall or a surface saturates.
inline MeasurementEnd bounded_measurement_end(double width, double extent, int strips) {
  std::vector<double> max_displacement(static_cast<std::size_t>(strips));
  for (int s = 0; s < strips; ++s) {
    const double yc = (s + 0.5) * width;
    max_displacement[std::size_t(s)] = 0.3 * std::max(width, std::min(yc, extent - yc));
  }
  return {StripGrid{0.0, width, strips, false}, std::nullopt, false, max_displacement};
}

/// Where the run is, for the guards' messages.
struct GuardContext {
  std::int64_t step = 0;
  double time = 0;  ///< t_i since the start of the compaction
  double max_overlap = 0.1;  ///< d
  /// Throws SimulationError "step N (t = T t_i): what".
  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream o;
    o << "step " << step << " (t = " << time << " t_i): " << what;
    throw SimulationError(o.str());
  }
};

template <class G>
class Driver final : public Simulation {
 public:
  using EngineType = typename G::EngineType;

  Driver(const Scene& scene, int threads) : scene_(scene), geometry_(scene), engine_(threads), rng_(scene.seed) {
    engine_.law = contact_law(scene.grains);
    engine_.dt = scene.run.dt_fraction * collision_time(engine_.law);
  }

  void prepare(const std::function<bool()>& stop = {}) override {
    if (prepared_) return;
    try {
      geometry_.build(engine_, rng_, stop);
    } catch (const InputError& e) {
      throw InputError(scene_.source_path + ": " + e.what());
    }
    try {
      engine_.initialise();
    } catch (const std::invalid_argument& e) {
      throw InputError(scene_.source_path + ": " + e.what());
    }
    geometry_.initialised(engine_);
    // The compaction has to find a packing at rest under P_w, not to follow a trajectory: it steps
    // at kCompactionDtFraction of the collision time (velocity Verlet is stable to ~0.3 of it for
    // a grain among its contacts). Measured against the run's dt (0.02) on PS of 3.6k grains: 16 and
    // 16 windows of 1 t_i (23 and 25 with the slower PS pressure control of before), the cell
    // height within 0.06%, in a quarter of the steps.
    const double run_dt = engine_.dt;
    engine_.dt = std::max(run_dt, kCompactionDtFraction * collision_time(engine_.law));
    const std::int64_t per_window = std::max<std::int64_t>(1, std::llround(1.0 / engine_.dt));
    int calm = 0;
    for (int window = 0; window < 400 && (calm < 10 || window < G::kMinCompactionWindows); ++window) {
      double sum = 0;
      for (std::int64_t k = 0; k < per_window; ++k) {
        step<false>();
        sum += geometry_.control_stress(engine_);
        if ((k & 255) == 0 && stop && stop()) throw RunStopped("stopped during the compaction");
      }
      calm = std::fabs(sum / double(per_window) - 1.0) < 0.02 ? calm + 1 : 0;
    }
    if (calm < 10)
      warnings_.push_back(std::string("compaction did not settle within 400 t_i (") + G::kCompactionStress +
                          " off by more than 2%)");
    compaction_steps_ = steps_done_;
    compaction_time_ = double(steps_done_) * engine_.dt;
    engine_.dt = run_dt;
    prepared_ = true;
  }

  RunData run(const ProgressCallback& progress = {}, const CheckpointHook& hook = {}) override {
    const std::int64_t warm_steps = std::llround(scene_.run.warmup / engine_.dt);
    const std::int64_t meas_steps = measured_steps();
    ProgressReporter reporter(progress, steps_done_);
    auto report = [&](const char* phase, double fraction, bool force) {
      reporter(phase, fraction, force, steps_done_, simulated_time(), engine_.grains.size());
    };
    auto checkpoint = [&] { offer_checkpoint(*this, hook, elapsed_before_, reporter.elapsed(), steps_done_, simulated_time()); };
    report("compaction", 0, true);
    prepare(hook.stop);
    start_drive();
    const double total_steps = double(steps_done_ - warm_done_ - meas_done_ + warm_steps + meas_steps);
    while (warm_done_ < warm_steps) {
      step<false>();
      ++warm_done_;
      if ((warm_done_ & 255) == 0) {
        report("warmup", double(steps_done_) / total_steps, false);
        checkpoint();
      }
    }

    // measurement
    const std::size_t n = geometry_.measured(engine_);
    begin_measurement(meas_steps, n);
    const std::int64_t series_every = series_interval(meas_steps);
    if (meas_done_ == 0) msd_event(0);
    for (std::int64_t k = meas_done_ + 1; k <= meas_steps; ++k) {
      const bool sample = measurement_->is_sample(k);
      if (sample)
        step<true>();
      else
        step<false>();
      if (sample) record_sample(k, series_every);
      msd_event(k);
      meas_done_ = k;
      if ((k & 255) == 0) {
        report("measurement", double(steps_done_) / total_steps, false);
        checkpoint();
      }
    }

    // results; the driver's state stays as it was, so that a checkpoint written after run() (a
    // failed final write) resumes to this same run file
    elapsed_before_ += reporter.elapsed();
    RunData data = results(meas_steps, n, elapsed_before_, engine_.threads());
    report("done", 1.0, true);
    return data;
  }

  void start_from(const Configuration& c) override {
    if (prepared_) throw std::logic_error("start_from after the packing");
    const double L = scene_.box.length;
    if (!(std::fabs(c.length - L) <= 1e-9 * L)) {
      std::ostringstream o;
      o << c.source << ": its box length is " << c.length << " d, the scene's box.length " << L
        << " d (set box.length to the configuration's)";
      throw InputError(o.str());
    }
    geometry_.adopt(engine_, c);
    try {
      engine_.initialise();
    } catch (const std::invalid_argument& e) {
      throw InputError(c.source + ": " + e.what());
    }
    geometry_.initialised(engine_);
    prepared_ = true;
    given_configuration_ = true;
  }

  RunData replay(const FrameSource& next, double wall_seconds, int processes) override {
    if (!prepared_) throw std::logic_error("replay before start_from");
    start_drive();
    const std::int64_t warm_steps = std::llround(scene_.run.warmup / engine_.dt);
    const std::int64_t meas_steps = measured_steps();
    const std::vector<std::int64_t> steps = frame_steps();
    const std::size_t n = geometry_.measured(engine_), total = engine_.grains.size();
    std::vector<std::uint32_t> index_of(total);  // configuration place -> grain index
    for (std::size_t i = 0; i < total; ++i) index_of[engine_.grains.id[i]] = std::uint32_t(i);
    std::int64_t series_every = 1;
    Frame f;
    std::size_t frame = 0;
    while (next(f)) {
      if (frame >= steps.size() || f.step != steps[frame]) {
        std::ostringstream o;
        o << "a frame at step " << f.step << " where the measurement needs "
          << (frame < steps.size() ? "step " + std::to_string(steps[frame]) : std::string("no more frames"));
        throw InputError(o.str());
      }
      set_frame(f, index_of);
      steps_done_ = warm_steps + f.step;
      if (frame == 0) {
        if (f.step != 0) throw InputError("the first frame is not at the start of the measurement");
        begin_measurement(meas_steps, n);
        series_every = series_interval(meas_steps);
      } else if (measurement_->is_sample(f.step)) {
        record_sample(f.step, series_every);
      }
      msd_event(f.step);
      meas_done_ = f.step;
      ++frame;
    }
    if (frame != steps.size()) {
      std::ostringstream o;
      o << frame << " frames for the " << steps.size() << " the measurement needs (did the run finish?)";
      throw InputError(o.str());
    }
    warm_done_ = warm_steps;
    return results(meas_steps, n, wall_seconds, processes);
  }

  std::vector<std::int64_t> frame_steps() const override {
    const std::int64_t meas_steps = measured_steps();
    FlowMeasurement m(measurement_plan(scene_, 1, meas_steps, engine_.dt, kBlocks));  // steps only
    const std::vector<double> y(1, 0.0);
    const std::vector<int> strip(1, 0);
    std::vector<std::int64_t> steps;
    for (std::int64_t k = 0; k <= meas_steps; ++k) {
      const bool sample = k >= 1 && m.is_sample(k), msd = m.msd_due(k);
      if (msd) m.add_msd(k, y, strip);
      if (k == 0 || sample || msd) steps.push_back(k);  // 0: the state the measurement starts from
    }
    return steps;
  }

  void save(StateWriter& w) const override { const_cast<Driver*>(this)->state(w); }

  void load(StateReader& r) override {
    const double dt = engine_.dt;
    state(r);
    if (!r.at_end()) throw InputError("checkpoint: data left after the state (written by another version?)");
    // a checkpoint is used only if it is a state this scene can be in
    require_state(engine_.dt == dt, "its time step differs from the scene's");
    // the compaction: at most 400 windows of about 1 t_i, before the warm-up and the measurement
    require_state(compaction_steps_ >= 0 && compaction_steps_ <= steps_done_ - warm_done_ - meas_done_ &&
                      std::isfinite(compaction_time_) && compaction_time_ >= 0 && compaction_time_ <= 401 &&
                      (compaction_steps_ > 0 || compaction_time_ == 0),
                  "its compaction counters are out of range");
    engine_.check_state();
    geometry_.check_state(engine_, scene_);
    const std::size_t n = geometry_.measured(engine_);
    check_run_counters(scene_, engine_.dt, n, steps_done_, warm_done_, meas_done_, measurement_.has_value());
    require_state(strips_ >= 0 && double(strips_) <= 4 * scene_.box.height / scene_.measure.bin_width + 4,
                  "its strip count does not fit the scene");
    if (measurement_) measurement_->check_state(plan(measured_steps()), n);
  }

  void drive_steps(std::int64_t steps) override {
    prepare();
    start_drive();
    for (std::int64_t k = 0; k < steps; ++k) step<false>();
  }
  const Grains& grains() const override { return engine_.grains; }
  EngineCounters counters() const override {
    return {engine_.grains.size(), geometry_.measured(engine_), engine_.rebuilds, engine_.contacts, engine_.dt};
  }
  void set_force_loop(std::optional<ForceKernel> kernel) override { engine_.force_kernel = kernel; }
  double control_stress() const override { return geometry_.control_stress(engine_); }
  double extent() const override { return geometry_.extent(engine_); }

  const EngineType& engine() const { return engine_; }
  const G& geometry() const { return geometry_; }

 private:
  static constexpr int kBlocks = 10;
  static constexpr double kCompactionDtFraction = 0.08;  ///< of the collision time

  std::int64_t measured_steps() const {
    return std::max<std::int64_t>(1, std::llround(scene_.run.duration / engine_.dt));
  }
  MeasurementPlan plan(std::int64_t meas_steps) const {
    return measurement_plan(scene_, strips_, meas_steps, engine_.dt, kBlocks);
  }
  /// t_i since the start of the compaction (the compaction steps at its own dt).
  double simulated_time() const { return compaction_time_ + double(steps_done_ - compaction_steps_) * engine_.dt; }
  void start_drive() {
    if (driving_) return;
    geometry_.start_drive(engine_, !given_configuration_);
    driving_ = true;
  }
  /// Steps between two entries of the series: a whole number of sampling intervals (the series
  /// are recorded at sample steps only), so that there are at most about 4000 and, on a long
  /// measurement, at least about 2000. (Not a multiple, it recorded only where both met: the PF
  /// H = 40 validation's 10000 t_i had 153 entries.)
  std::int64_t series_interval(std::int64_t meas_steps) const {
    const std::int64_t every = measurement_->sample_every();  // begin_measurement made it
    const std::int64_t wanted = std::max<std::int64_t>(1, meas_steps / 4000);
    return every * ((wanted + every - 1) / every);
  }
  /// The strips, the measurement and the MSD frame's reference extent, at the measurement start.
  void begin_measurement(std::int64_t meas_steps, std::size_t n) {
    if (!measurement_) {
      strips_ = geometry_.strips(engine_);
      start_measurement(measurement_, scene_, plan(meas_steps), n, engine_.grains.size());
    }
    if (meas_done_ == 0) msd_reference_ = geometry_.extent(engine_);
    y_by_id_.assign(n, 0.0);
    strip_by_id_.assign(n, 0);
  }
  void msd_event(std::int64_t k) {
    if (!measurement_->msd_due(k)) return;
    const double scale = scene_.measure.msd_frame == "breathing" ? msd_reference_ / geometry_.extent(engine_) : 1.0;
    geometry_.msd_frame(engine_, scale, strips_, y_by_id_, strip_by_id_);
    measurement_->add_msd(k, y_by_id_, strip_by_id_);
  }
  /// A profile sample of the state after step k (its contacts recorded), and the series.
  void record_sample(std::int64_t k, std::int64_t series_every) {
    measurement_->add_sample(k, geometry_.sample_grid(engine_, strips_), engine_.grains, engine_.records,
                             geometry_.measured(engine_), geometry_.sample_origin(engine_));
    extent_sum_ += geometry_.extent(engine_);
    ++samples_;
    if (k % series_every == 0) {
      series_["t"].push_back(simulated_time());
      geometry_.add_series(engine_, series_);
    }
  }
  RunData results(std::int64_t meas_steps, std::size_t n, double wall_seconds, int threads) const {
    RunData data;
    data.series = series_;
    const double mean_extent = samples_ ? extent_sum_ / double(samples_) : geometry_.extent(engine_);
    const MeasurementEnd end = geometry_.measurement_end(mean_extent, strips_);
    std::vector<std::string> warnings = warnings_;
    measurement_->finish(data, end.grid, end.velocity_jump, end.bulk, end.max_displacement, warnings);
    data.steadiness = series_trends(data.series, std::vector<std::string>(std::begin(G::kSteadiness),
                                                                          std::end(G::kSteadiness)));
    data.steady = steady(data.steadiness);
    add_steadiness_warnings(data.steadiness, warnings);
    data.stats = run_stats(steps_done_, n, engine_.grains.size() - n, engine_.dt, simulated_time(), meas_steps,
                           wall_seconds, threads);
    data.warnings = warnings;
    return data;
  }
  /// The state of a frame: grains, contacts (forces on the grains, stress sums) and what the
  /// geometry derives from them (wall lines and forces; the PS cell height).
  void set_frame(const Frame& f, const std::vector<std::uint32_t>& index_of) {
    Grains& g = engine_.grains;
    const std::size_t total = g.size();
    for (const auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.omega})
      if (v->size() != total) {
        std::ostringstream o;
        o << "a frame of " << v->size() << " grains for the configuration's " << total;
        throw InputError(o.str());
      }
    if (!f.image_y.empty() && f.image_y.size() != total) throw InputError("a frame's image counts do not match its grains");
    for (std::size_t p = 0; p < total; ++p) {
      const std::size_t i = index_of[p];
      g.x[i] = f.x[p], g.y[i] = f.y[p], g.vx[i] = f.vx[p], g.vy[i] = f.vy[p], g.omega[i] = f.omega[p];
      g.image_y[i] = f.image_y.empty() ? 0 : f.image_y[p];
      g.fx[i] = g.fy[i] = g.torque[i] = 0;
    }
    engine_.records.clear();
    double sxx = 0, sxy = 0, syy = 0;
    for (const ContactRecord& c : f.contacts) {
      if (c.i >= total || c.j >= total) throw InputError("a frame's contact names a grain out of range");
      const std::uint32_t i = index_of[c.i], j = index_of[c.j];
      engine_.records.push_back({i, j, c.fx, c.fy, c.lx, c.ly});
      g.fx[i] += c.fx, g.fy[i] += c.fy, g.fx[j] -= c.fx, g.fy[j] -= c.fy;
      sxx += c.fx * c.lx, sxy += c.fx * c.ly, syy += c.fy * c.ly;
    }
    engine_.contacts = engine_.records.size();
    engine_.contact_stress_xx = sxx, engine_.contact_stress_xy = sxy, engine_.contact_stress_yy = syy;
    double kin = 0;
    for (std::size_t i = 0; i < engine_.mobile(); ++i) kin += g.mass[i] * g.vy[i] * g.vy[i];
    engine_.kinetic_yy = kin;
    geometry_.observed(engine_, f.box_height);
  }

  template <bool kRecord>
  void step() {
    const double y_scale = geometry_.before_step(engine_);
    engine_.template step<kRecord>(y_scale);
    geometry_.after_step(engine_);
    ++steps_done_;
    const GuardContext at{steps_done_, simulated_time()};
    if (!std::isfinite(engine_.kinetic_yy)) at.fail("a grain velocity became NaN or inf");
    if (engine_.max_overlap > at.max_overlap) {
      std::ostringstream o;
      o << "a contact overlaps by " << engine_.max_overlap << " d (> " << at.max_overlap
        << " d): the grains are too soft for the pressure or the drive, or dt_fraction is too large";
      at.fail(o.str());
    }
    geometry_.check_guards(engine_, at);
  }

  template <class A>
  void state(A& a) {
    a.tag(G::kTag);
    a.io(prepared_), a.io(driving_), a.io(steps_done_), a.io(compaction_steps_), a.io(compaction_time_), a.io(warnings_);
    archive_rng(a, rng_);
    engine_.state(a);
    geometry_.state(a);
    a.io(warm_done_), a.io(meas_done_), a.io(strips_), a.io(series_), a.io(extent_sum_), a.io(samples_);
    a.io(elapsed_before_), a.io(msd_reference_);
    archive_measurement(a, measurement_);
    a.tag("driver_end");
  }

  Scene scene_;
  G geometry_;
  EngineType engine_;
  std::mt19937_64 rng_;
  bool prepared_ = false, driving_ = false;
  std::int64_t steps_done_ = 0;
  std::int64_t compaction_steps_ = 0;  ///< steps of the compaction, at its own dt
  double compaction_time_ = 0;         ///< t_i of the compaction
  std::vector<std::string> warnings_;
  // where the run is (checkpointed with the rest)
  std::int64_t warm_done_ = 0, meas_done_ = 0;
  int strips_ = 0;
  double msd_reference_ = 0;  ///< MSD frame: the extent at the start of the measurement
  std::optional<FlowMeasurement> measurement_;
  std::vector<double> y_by_id_;   ///< MSD frame buffers (not state)
  std::vector<int> strip_by_id_;
  bool given_configuration_ = false;  ///< started from a configuration: no affine start profile
  Series series_;
  double extent_sum_ = 0;  ///< of the extent over the samples (its mean gives the profiles' grid)
  std::int64_t samples_ = 0;
  double elapsed_before_ = 0;  ///< wall seconds of the run's earlier segments (before a resume)
};

}  // namespace nlgran::dem

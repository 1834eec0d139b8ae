#include "dem/plane_shear.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/error.h"
#include "dem/flow_measurement.h"
#include "dem/packing.h"
#include "dem/run_phase.h"
#include "dem/steadiness.h"

namespace nlgran::dem {

namespace {
constexpr double kShearPressureTime = 1.0;       // tau_p in shear, t_i
constexpr double kCompactionPressureTime = 0.2;  // tau_p in the compaction, t_i
// In shear the height also responds over a fixed strain: dlnH/dt gets (sigma_yy - 1) c I. The
// pressure's sensitivity to density falls with I (d ln P / d ln phi ~ 320 at I = 0.01, ~25 at
// I = 0.2), so with 1/(E tau_p) alone the height relaxed in ~3 t_i at I = 0.01 but ~40 t_i at
// I = 0.2, and sigma_yy wandered by several % over 100 t_i there.
constexpr double kStrainPressureGain = 0.1;
constexpr double kMaxOverlap = 0.1;  // d
constexpr int kBlocks = 10;
}  // namespace

PlaneShear::PlaneShear(const Scene& scene, int threads)
    : scene_(scene), engine_(threads), rng_(scene.seed), shear_rate_(scene.drive.inertial_number) {
  if (scene.geometry != Geometry::plane_shear)
    throw InputError(scene.source_path + ": PlaneShear needs geometry = \"plane_shear\"");
  engine_.law = ContactLaw::from_material(scene.grains);
  engine_.dt = scene.run.dt_fraction *
               mean_collision_time(engine_.law.normal_stiffness, engine_.law.damping_ratio);
}

double PlaneShear::normal_stress() const {
  const auto& b = engine_.box;
  return (engine_.contact_stress_yy + engine_.kinetic_yy) / (b.length * b.height);
}

double PlaneShear::pressure_scale(double tau) const {
  const double gain =
      1.0 / (scene_.grains.stiffness * tau) + (shearing_ ? kStrainPressureGain * shear_rate_ : 0.0);
  const double strain_rate = (normal_stress() - 1.0) * gain;
  const double d = std::clamp(strain_rate * engine_.dt, -1e-4, 1e-4);
  return 1.0 + d;
}

void PlaneShear::pressure_controlled_step(bool record) {
  const double tau = shearing_ ? kShearPressureTime : kCompactionPressureTime;
  const double s = pressure_scale(tau);
  auto& box = engine_.box;
  box.height *= s;
  box.shear_velocity = shearing_ ? shear_rate_ * box.height : 0.0;
  if (record)
    engine_.step<true>(s);
  else
    engine_.step<false>(s);
  ++steps_done_;
  if (!std::isfinite(engine_.kinetic_yy) || !std::isfinite(box.height)) {
    std::ostringstream o;
    o << "step " << steps_done_ << ": a grain velocity became NaN or inf";
    throw SimulationError(o.str());
  }
  if (engine_.max_overlap > kMaxOverlap) {
    std::ostringstream o;
    o << "step " << steps_done_ << ": a contact overlaps by " << engine_.max_overlap
      << " d (> 0.1 d): the grains are too soft for the pressure, or dt_fraction is too large";
    throw SimulationError(o.str());
  }
}

void PlaneShear::prepare(const std::function<bool()>& stop) {
  if (prepared_) return;
  PackingRequest req;
  req.length = scene_.box.length;
  req.height = scene_.box.height;
  req.periodic_y = true;
  req.packing_fraction = scene_.box.packing_fraction;
  req.polydispersity = scene_.grains.polydispersity;
  req.stop = stop;
  try {
    generate_loose_packing(req, rng_, engine_.grains);
  } catch (const InputError& e) {
    throw InputError(scene_.source_path + ": " + e.what());
  }
  engine_.box = LeesEdwardsBox{scene_.box.length, scene_.box.height, 0.0, 0.0};
  try {
    engine_.initialise();
  } catch (const std::invalid_argument& e) {
    throw InputError(scene_.source_path + ": " + e.what());
  }
  // compaction under P_w without shear
  const std::int64_t per_window = std::max<std::int64_t>(1, std::llround(1.0 / engine_.dt));
  int calm_windows = 0;
  for (int window = 0; window < 400 && calm_windows < 10; ++window) {
    double sum = 0;
    for (std::int64_t k = 0; k < per_window; ++k) {
      pressure_controlled_step(false);
      sum += normal_stress();
      if ((k & 255) == 0 && stop && stop()) throw RunStopped("stopped during the compaction");
    }
    const double mean = sum / double(per_window);
    calm_windows = std::fabs(mean - 1.0) < 0.02 ? calm_windows + 1 : 0;
  }
  if (calm_windows < 10)
    warnings_.push_back("compaction did not settle within 400 t_i (pressure off by more than 2%)");
  prepared_ = true;
}

void PlaneShear::start_shear() {
  if (shearing_) return;
  auto& g = engine_.grains;
  const double centre = 0.5 * engine_.box.height;
  for (std::size_t i = 0; i < g.size(); ++i) g.vx[i] += shear_rate_ * (g.y[i] - centre);
  engine_.box.shear_velocity = shear_rate_ * engine_.box.height;
  shearing_ = true;
}

void PlaneShear::shear_steps(std::int64_t steps) {
  prepare();
  start_shear();
  for (std::int64_t k = 0; k < steps; ++k) pressure_controlled_step(false);
}

template <class A>
void PlaneShear::state(A& a) {
  a.tag("plane_shear");
  a.io(shear_rate_), a.io(prepared_), a.io(shearing_), a.io(steps_done_), a.io(warnings_);
  archive_rng(a, rng_);
  engine_.state(a);
  a.io(warm_done_), a.io(meas_done_), a.io(series_), a.io(height_sum_), a.io(height_samples_),
      a.io(elapsed_before_);
  a.io(msd_reference_height_);
  archive_measurement(a, measurement_);
  a.tag("plane_shear_end");
}

RunData PlaneShear::run(const ProgressCallback& progress, const CheckpointHook& hook) {
  const std::int64_t warm_steps = std::llround(scene_.run.warmup / engine_.dt);
  const std::int64_t meas_steps =
      std::max<std::int64_t>(1, std::llround(scene_.run.duration / engine_.dt));
  ProgressReporter reporter(progress, steps_done_);
  auto report = [&](const char* phase, double fraction, bool force) {
    reporter(phase, fraction, force, steps_done_, engine_.dt, engine_.grains.size());
  };

  report("compaction", 0, true);
  prepare(hook.stop);
  start_shear();
  const std::size_t n = engine_.grains.size();
  const double total_steps =
      double(steps_done_ - warm_done_ - meas_done_ + warm_steps + meas_steps);
  for (; warm_done_ < warm_steps;) {
    pressure_controlled_step(false);
    ++warm_done_;
    if ((warm_done_ & 255) == 0) {
      report("warmup", double(steps_done_) / total_steps, false);
      offer_checkpoint(*this, hook, elapsed_before_, reporter.elapsed(), steps_done_, engine_.dt);
    }
  }

  // measurement
  const int strips = std::max(1, int(std::lround(scene_.box.height / scene_.measure.bin_width)));
  if (!measurement_) {
    start_measurement(measurement_, scene_,
                      measurement_plan(scene_, strips, meas_steps, engine_.dt, kBlocks), n);
  }
  FlowMeasurement& measurement = *measurement_;
  std::vector<double> y_unwrapped(n);
  std::vector<int> strip_of(n);
  // the MSD frame: y in units of the cell height at the start of the measurement, so that the
  // affine breathing of the pressure-controlled cell does not count as displacement
  if (meas_done_ == 0) msd_reference_height_ = engine_.box.height;
  const bool breathing = scene_.measure.msd_frame == "breathing";
  auto msd_events = [&](std::int64_t k) {
    if (!measurement.msd_due(k)) return;
    const auto& g = engine_.grains;
    const double h = engine_.box.height;
    const double scale = breathing ? msd_reference_height_ / h : 1.0;
    const StripGrid grid{0.0, h / strips, strips, true};
    for (std::size_t i = 0; i < n; ++i) {
      y_unwrapped[g.id[i]] = (g.y[i] + double(g.image_y[i]) * h) * scale;
      strip_of[g.id[i]] = grid.index(g.y[i]);
    }
    measurement.add_msd(k, y_unwrapped, strip_of);
  };

  auto& series = series_;
  const std::int64_t series_every =
      std::max<std::int64_t>(measurement.sample_every(), meas_steps / 4000);
  if (meas_done_ == 0) msd_events(0);
  for (std::int64_t k = meas_done_ + 1; k <= meas_steps; ++k) {
    const bool sample = measurement.is_sample(k);
    pressure_controlled_step(sample);
    if (sample) {
      const auto& box = engine_.box;
      const StripGrid grid{0.0, box.height / strips, strips, true};
      measurement.add_sample(k, grid, engine_.grains, engine_.records, n);
      height_sum_ += box.height;
      ++height_samples_;
      if (k % series_every == 0) {
        const double area = box.length * box.height;
        const double syy = normal_stress();
        series["t"].push_back(double(steps_done_) * engine_.dt);
        series["height"].push_back(box.height);
        series["sigma_yy"].push_back(syy);
        series["mu"].push_back(std::fabs(engine_.contact_stress_xy / area) / syy);
        series["kinetic_energy"].push_back(engine_.kinetic_energy());
        series["contacts_per_grain"].push_back(2.0 * double(engine_.contacts) / double(n));
      }
    }
    msd_events(k);
    meas_done_ = k;
    if ((k & 255) == 0) {
      report("measurement", double(steps_done_) / total_steps, false);
      offer_checkpoint(*this, hook, elapsed_before_, reporter.elapsed(), steps_done_, engine_.dt);
    }
  }

  // results
  RunData data;
  data.series = series_;
  const double mean_height =
      height_samples_ ? height_sum_ / double(height_samples_) : engine_.box.height;
  const StripGrid mean_grid{0.0, mean_height / strips, strips, true};
  // the driver's state stays as it was: a checkpoint written after run() (a failed final write)
  // resumes to this same run file
  std::vector<std::string> warnings = warnings_;
  measurement.finish(data, mean_grid, shear_rate_ * mean_height, true, {}, warnings);
  elapsed_before_ += reporter.elapsed();
  data.stats =
      run_stats(steps_done_, n, 0, engine_.dt, meas_steps, elapsed_before_, engine_.threads());
  data.steadiness = series_trends(data.series, {"height", "sigma_yy", "mu", "kinetic_energy"});
  data.steady = steady(data.steadiness);
  add_steadiness_warnings(data.steadiness, warnings);
  data.warnings = warnings;
  report("done", 1.0, true);
  return data;
}

}  // namespace nlgran::dem

namespace nlgran::dem {
void PlaneShear::save(StateWriter& w) const {
  const_cast<PlaneShear*>(this)->state(w);
}
void PlaneShear::load(StateReader& r) {
  const double dt = engine_.dt;
  state(r);
  if (!r.at_end())
    throw InputError("checkpoint: data left after the state (written by another version?)");
  // a checkpoint is used only if it is a state this scene can be in
  require_state(engine_.dt == dt, "its time step differs from the scene's");
  engine_.check_state();
  const std::size_t n = engine_.grains.size();
  check_run_counters(scene_, engine_.dt, n, steps_done_, warm_done_, meas_done_, measurement_.has_value());
  const std::int64_t meas_steps =
      std::max<std::int64_t>(1, std::llround(scene_.run.duration / engine_.dt));
  const int strips = std::max(1, int(std::lround(scene_.box.height / scene_.measure.bin_width)));
  if (measurement_)
    measurement_->check_state(measurement_plan(scene_, strips, meas_steps, engine_.dt, kBlocks), n);
}
}  // namespace nlgran::dem

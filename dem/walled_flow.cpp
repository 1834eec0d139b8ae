#include "dem/walled_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/error.h"
#include "dem/flow_measurement.h"
#include "dem/packing.h"
#include "dem/restitution.h"
#include "dem/rough_wall.h"
#include "dem/run_phase.h"
#include "dem/steadiness.h"

namespace nlgran::dem {

namespace {
constexpr double kMaxOverlap = 0.1;  // d
constexpr int kBlocks = 10;
constexpr double kWallGap = 0.05;  // d, between the loose packing and the wall grains' tops
}  // namespace

WalledFlow::WalledFlow(const Scene& scene, int threads)
    : scene_(scene), engine_(threads), rng_(scene.seed) {
  if (scene.geometry == Geometry::plane_shear)
    throw InputError(scene.source_path + ": WalledFlow needs a walled geometry");
  engine_.law = ContactLaw::from_material(scene.grains);
  engine_.dt = scene.run.dt_fraction *
               mean_collision_time(engine_.law.normal_stiffness, engine_.law.damping_ratio);
}

void WalledFlow::prepare(const std::function<bool()>& stop) {
  if (prepared_) return;
  const double L = scene_.box.length, H = scene_.box.height;
  const double p = scene_.grains.polydispersity;
  wall_radius_max_ = 1 + p;
  // Flowing grains: a loose packing filling packing_fraction of L x H, placed above the bottom
  // wall's grains; the top wall just above it.
  PackingRequest req;
  req.length = L;
  req.height = H;
  req.y_min = wall_radius_max_ + kWallGap;
  req.periodic_y = false;
  req.packing_fraction = scene_.box.packing_fraction;
  req.polydispersity = p;
  req.stop = stop;
  Grains flow;
  try {
    generate_loose_packing(req, rng_, flow);
  } catch (const InputError& e) {
    throw InputError(scene_.source_path + ": " + e.what());
  }
  flowing_ = flow.size();
  const auto bottom = rough_wall(L, p, rng_);
  const auto top = rough_wall(L, p, rng_);
  Grains& g = engine_.grains;
  g.resize(flowing_ + bottom.size() + top.size());
  for (std::size_t i = 0; i < flowing_; ++i) {
    g.x[i] = flow.x[i], g.y[i] = flow.y[i];
    g.set_diameter(i, 2 * flow.radius[i]);
  }
  bottom_ = Wall{flowing_, bottom.size(), 0.0};
  top_ = Wall{flowing_ + bottom.size(), top.size(), req.y_min + H + kWallGap + wall_radius_max_};
  for (const auto* w : {&bottom_, &top_}) {
    const auto& row = w == &bottom_ ? bottom : top;
    for (std::size_t k = 0; k < w->count; ++k) {
      const std::size_t i = w->first + k;
      g.x[i] = row[k].x, g.y[i] = w->line;
      g.set_diameter(i, row[k].diameter);
      g.inv_mass[i] = 0, g.inv_inertia[i] = 0;  // rigid: moved by this driver, not by the kicks
    }
  }
  for (Wall* w : {&bottom_, &top_})
    for (std::size_t k = 0; k < w->count; ++k) w->mass += g.mass[w->first + k];
  top_.pressure_controlled = true;
  top_.external_force = -L;  // P_w = 1
  bottom_.pressure_controlled = scene_.geometry == Geometry::poiseuille;
  bottom_.external_force = L;

  engine_.mobile_count = flowing_;
  engine_.box = PeriodicXBox{L, H, 0.0};
  if (scene_.geometry == Geometry::plane_shear_gravity)
    engine_.body_force = UniformBodyForce{0.0, -scene_.drive.gravity};
  try {
    engine_.initialise();
  } catch (const std::invalid_argument& e) {
    throw InputError(scene_.source_path + ": " + e.what());
  }
  sum_wall_forces();
  // Compaction under P_w until the top wall's normal stress has stayed within 2% of P_w (window
  // means over 1 t_i) for 10 t_i, at least 20 t_i, at most 400 t_i.
  const std::int64_t per_window = std::max<std::int64_t>(1, std::llround(1.0 / engine_.dt));
  int calm = 0;
  for (int window = 0; window < 400 && (calm < 10 || window < 20); ++window) {
    double sum = 0;
    for (std::int64_t k = 0; k < per_window; ++k) {
      step(false);
      sum += top_.fy / L;
      if ((k & 255) == 0 && stop && stop()) throw RunStopped("stopped during the compaction");
    }
    calm = std::fabs(sum / double(per_window) - 1.0) < 0.02 ? calm + 1 : 0;
  }
  if (calm < 10)
    warnings_.push_back(
        "compaction did not settle within 400 t_i (wall stress off by more than 2%)");
  prepared_ = true;
}

void WalledFlow::half_kick_walls() {
  const double half = 0.5 * engine_.dt;
  for (Wall* w : {&bottom_, &top_})
    if (w->pressure_controlled) w->vy += half * (w->fy + w->external_force) / w->mass;
}

void WalledFlow::set_wall_velocities() {
  Grains& g = engine_.grains;
  for (const Wall* w : {&bottom_, &top_})
    for (std::size_t i = w->first; i < w->first + w->count; ++i)
      g.vx[i] = w->vx, g.vy[i] = w->vy, g.omega[i] = 0;
}

void WalledFlow::sum_wall_forces() {
  const Grains& g = engine_.grains;
  for (Wall* w : {&bottom_, &top_}) {
    w->fx = w->fy = 0;
    for (std::size_t i = w->first; i < w->first + w->count; ++i) w->fx += g.fx[i], w->fy += g.fy[i];
    w->line = g.y[w->first];
  }
}

void WalledFlow::step(bool record) {
  half_kick_walls();
  set_wall_velocities();
  if (record)
    engine_.step<true>();
  else
    engine_.step<false>();
  sum_wall_forces();
  half_kick_walls();
  set_wall_velocities();
  ++steps_done_;
  check_guards();
}

void WalledFlow::check_guards() const {
  auto stop = [&](const std::string& what) {
    std::ostringstream o;
    o << "step " << steps_done_ << " (t = " << double(steps_done_) * engine_.dt
      << " t_i): " << what;
    throw SimulationError(o.str());
  };
  if (!std::isfinite(engine_.kinetic_yy) || !std::isfinite(top_.line) ||
      !std::isfinite(bottom_.line))
    stop("a velocity or a wall position became NaN or inf");
  if (engine_.max_overlap > kMaxOverlap) {
    std::ostringstream o;
    o << "overlap " << engine_.max_overlap << " d exceeds " << kMaxOverlap
      << " d (time step too large for the stiffness, or the drive too strong)";
    stop(o.str());
  }
  if (separation() < 2 * wall_radius_max_ + 0.5) {
    std::ostringstream o;
    o << "the walls met (separation " << separation() << " d)";
    stop(o.str());
  }
  if (steps_done_ % 64 == 0) {
    const Grains& g = engine_.grains;
    for (std::size_t i = 0; i < flowing_; ++i)
      if (!(g.y[i] > bottom_.line - 0.5) || !(g.y[i] < top_.line + 0.5)) {
        std::ostringstream o;
        o << "grain " << g.id[i] << " left the flow through the "
          << (g.y[i] > top_.line ? "top" : "bottom") << " wall (y = " << g.y[i] << ", walls at "
          << bottom_.line << " and " << top_.line << ")";
        stop(o.str());
      }
  }
}

void WalledFlow::start_drive() {
  if (driving_) return;
  if (scene_.geometry == Geometry::plane_shear_gravity) {
    const double v_w = scene_.drive.wall_velocity, h = separation();
    top_.vx = v_w;
    Grains& g = engine_.grains;
    for (std::size_t i = 0; i < flowing_; ++i) g.vx[i] += v_w * (g.y[i] - bottom_.line) / h;
    engine_.box.height = h;
    engine_.box.shear_velocity = v_w;  // the list criterion measures against the mean shear
  } else {
    engine_.body_force = UniformBodyForce{scene_.drive.gravity, 0.0};
  }
  set_wall_velocities();
  driving_ = true;
}

template <class A>
void WalledFlow::state(A& a) {
  a.tag("walled_flow");
  a.io(bottom_), a.io(top_), a.io(flowing_), a.io(wall_radius_max_), a.io(prepared_),
      a.io(driving_);
  a.io(steps_done_), a.io(warnings_);
  archive_rng(a, rng_);
  engine_.state(a);
  a.io(warm_done_), a.io(meas_done_), a.io(strips_), a.io(series_), a.io(separation_sum_),
      a.io(samples_);
  a.io(elapsed_before_), a.io(msd_reference_separation_);
  archive_measurement(a, measurement_);
  a.tag("walled_flow_end");
}

RunData WalledFlow::run(const ProgressCallback& progress, const CheckpointHook& hook) {
  const std::int64_t warm_steps = std::llround(scene_.run.warmup / engine_.dt);
  const std::int64_t meas_steps =
      std::max<std::int64_t>(1, std::llround(scene_.run.duration / engine_.dt));
  ProgressReporter reporter(progress, steps_done_);
  auto report = [&](const char* phase, double fraction, bool force) {
    reporter(phase, fraction, force, steps_done_, engine_.dt, engine_.grains.size());
  };
  report("compaction", 0, true);
  prepare(hook.stop);
  start_drive();
  const std::size_t n_all = engine_.grains.size();
  const std::int64_t steps_before_warmup = steps_done_ - warm_done_ - meas_done_;
  const double total_steps = double(steps_before_warmup + warm_steps + meas_steps);
  for (; warm_done_ < warm_steps;) {
    step(false);
    ++warm_done_;
    if ((warm_done_ & 255) == 0) {
      report("warmup", double(steps_done_) / total_steps, false);
      offer_checkpoint(*this, hook, elapsed_before_, reporter.elapsed(), steps_done_, engine_.dt);
    }
  }

  // measurement
  const double w = scene_.measure.bin_width;
  if (!measurement_) {
    strips_ = std::max(1, int(std::lround(separation() / w)));
    start_measurement(measurement_, scene_,
                      measurement_plan(scene_, strips_, meas_steps, engine_.dt, kBlocks), flowing_);
  }
  FlowMeasurement& measurement = *measurement_;
  const int strips = strips_;
  const bool poiseuille = scene_.geometry == Geometry::poiseuille;
  std::vector<double> y_frame(flowing_);
  std::vector<int> strip_of(flowing_);
  if (meas_done_ == 0) msd_reference_separation_ = separation();
  const bool breathing = scene_.measure.msd_frame == "breathing";
  auto msd_events = [&](std::int64_t k) {
    if (!measurement.msd_due(k)) return;
    const Grains& g = engine_.grains;
    // PSG: the fixed bottom wall is the frame. PF: both walls move; the flowing grains' centre
    // of mass (which momentum balance keeps nearly still) is, so wall jitter does not enter.
    double origin = bottom_.line;
    if (poiseuille) {
      origin = 0;
      for (std::size_t i = 0; i < flowing_; ++i) origin += g.y[i];
      origin /= double(flowing_);
    }
    // the affine breathing of the packing between the walls (the pressure-controlled wall moving)
    // is taken out: distances from the origin scaled by a fixed over the current separation
    const double scale = breathing ? msd_reference_separation_ / separation() : 1.0;
    const StripGrid grid{bottom_.line, w, strips, false};
    for (std::size_t i = 0; i < flowing_; ++i) {
      y_frame[g.id[i]] = (g.y[i] - origin) * scale;
      strip_of[g.id[i]] = grid.index(g.y[i]);
    }
    measurement.add_msd(k, y_frame, strip_of);
  };

  auto& series = series_;
  const std::int64_t series_every =
      std::max<std::int64_t>(measurement.sample_every(), meas_steps / 4000);
  const double L = scene_.box.length;
  if (meas_done_ == 0) msd_events(0);
  for (std::int64_t k = meas_done_ + 1; k <= meas_steps; ++k) {
    const bool sample = measurement.is_sample(k);
    step(sample);
    if (sample) {
      const StripGrid grid{bottom_.line, w, strips, false};
      measurement.add_sample(k, grid, engine_.grains, engine_.records, flowing_, bottom_.line);
      separation_sum_ += separation();
      ++samples_;
      if (k % series_every == 0) {
        series["t"].push_back(double(steps_done_) * engine_.dt);
        series["top_wall_y"].push_back(top_.line);
        series["bottom_wall_y"].push_back(bottom_.line);
        series["separation"].push_back(separation());
        series["top_wall_normal_stress"].push_back(top_.fy / L);
        series["top_wall_stress_ratio"].push_back(top_.fy != 0 ? std::fabs(top_.fx / top_.fy)
                                                               : 0.0);
        series["bottom_wall_normal_stress"].push_back(-bottom_.fy / L);
        series["bottom_wall_stress_ratio"].push_back(
            bottom_.fy != 0 ? std::fabs(bottom_.fx / bottom_.fy) : 0.0);
        series["kinetic_energy"].push_back(engine_.kinetic_energy());
        series["contacts_per_grain"].push_back(2.0 * double(engine_.contacts) / double(flowing_));
        double vx = 0;
        for (std::size_t i = 0; i < flowing_; ++i) vx += engine_.grains.vx[i];
        series["mean_vx"].push_back(vx / double(flowing_));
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
  const StripGrid mean_grid{0.0, w, strips, false};
  const double mean_separation = samples_ ? separation_sum_ / double(samples_) : separation();
  std::vector<double> max_displacement(static_cast<std::size_t>(strips));
  for (int s = 0; s < strips; ++s) {
    const double yc = (s + 0.5) * w;
    max_displacement[std::size_t(s)] = 0.3 * std::max(w, std::min(yc, mean_separation - yc));
  }
  // the driver's state stays as it was: a checkpoint written after run() (a failed final write)
  // resumes to this same run file
  std::vector<std::string> warnings = warnings_;
  measurement.finish(data, mean_grid, std::nullopt, false, max_displacement, warnings);

  data.steadiness = series_trends(data.series, {"separation", "top_wall_stress_ratio", "kinetic_energy", "mean_vx"});
  data.steady = steady(data.steadiness);
  add_steadiness_warnings(data.steadiness, warnings);

  elapsed_before_ += reporter.elapsed();
  data.stats = run_stats(steps_done_, flowing_, n_all - flowing_, engine_.dt, meas_steps,
                         elapsed_before_, engine_.threads());
  data.warnings = warnings;
  report("done", 1.0, true);
  return data;
}

}  // namespace nlgran::dem

namespace nlgran::dem {
void WalledFlow::save(StateWriter& w) const {
  const_cast<WalledFlow*>(this)->state(w);
}
void WalledFlow::load(StateReader& r) {
  const double dt = engine_.dt;
  state(r);
  if (!r.at_end())
    throw InputError("checkpoint: data left after the state (written by another version?)");
  // a checkpoint is used only if it is a state this scene can be in
  require_state(engine_.dt == dt, "its time step differs from the scene's");
  engine_.check_state();
  const std::size_t n = engine_.grains.size();
  require_state(flowing_ > 0 && flowing_ == engine_.mobile_count && bottom_.first == flowing_ &&
                    top_.first == bottom_.first + bottom_.count && top_.first + top_.count == n,
                "its walls do not match the grains");
  check_run_counters(scene_, engine_.dt, flowing_, steps_done_, warm_done_, meas_done_, measurement_.has_value());
  const std::int64_t meas_steps =
      std::max<std::int64_t>(1, std::llround(scene_.run.duration / engine_.dt));
  require_state(
      strips_ >= 0 && double(strips_) <= 4 * scene_.box.height / scene_.measure.bin_width + 4,
      "its strip count does not fit the scene");
  if (measurement_)
    measurement_->check_state(measurement_plan(scene_, strips_, meas_steps, engine_.dt, kBlocks),
                              flowing_);
}
}  // namespace nlgran::dem

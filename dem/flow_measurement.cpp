#include "dem/flow_measurement.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "dem/diffusivity_fit.h"

namespace nlgran::dem {

namespace {
/// MSD curves are trusted to a tenth of the measurement (fewer independent intervals beyond); the
/// recorder serves these lags from every origin.
double trusted_lag(const MeasurementPlan& p) { return 0.1 * double(p.steps) * p.dt; }
}  // namespace

MsdSchedule msd_schedule(const MeasurementPlan& p) {
  MsdSchedule s;
  s.origins = p.msd_origins;
  s.lags = p.msd_lags;
  s.first_step = 0;
  s.steps = p.steps;
  s.dt = p.dt;
  s.min_lag = std::max(p.dt, 0.01);
  s.strips = p.strips;
  s.all_origins_until = trusted_lag(p);
  return s;
}

FlowMeasurement::FlowMeasurement(const MeasurementPlan& plan)
    : plan_(plan),
      sample_every_(std::max<std::int64_t>(
          1, std::min<std::int64_t>(std::llround(0.1 / plan.dt), plan.steps / 200 > 0 ? plan.steps / 200 : 1))),
      profiles_(plan.strips, plan.blocks, plan.length),
      rng_(plan.seed ^ 0x9e3779b97f4a7c15ULL),
      msd_(msd_schedule(plan), rng_) {}

void FlowMeasurement::add_sample(std::int64_t k, const StripGrid& grid, const Grains& grains,
                                 const std::vector<ContactRecord>& contacts, std::size_t counted, double y_origin) {
  const int block = int(std::min<std::int64_t>(plan_.blocks - 1, (k - 1) * plan_.blocks / plan_.steps));
  const double t = double(k) * plan_.dt;
  profiles_.add_sample(block, t, grid, grains, contacts, counted);
  if (cage_events_) cages_.sample(t, grid, grains, counted, y_origin);
  if (trajectory_every_ > 0 && (k / sample_every_) % trajectory_every_ == 0) record_frame(t, grid, grains, counted, y_origin);
}

void FlowMeasurement::record_frame(double t, const StripGrid& grid, const Grains& grains, std::size_t counted,
                                   double y_origin) {
  const std::size_t n = grains.size();
  if (std::int64_t(n) != trajectory_grains_) throw std::logic_error("trajectory frame of another grain count");
  if (trajectory_diameter_.empty()) {  // the grains' sizes and kinds, once (they do not change)
    trajectory_diameter_.resize(n);
    trajectory_kind_.assign(n, 0);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;  // the wall grains' extent in y
    for (std::size_t i = counted; i < n; ++i) lo = std::min(lo, grains.y[i]), hi = std::max(hi, grains.y[i]);
    for (std::size_t i = 0; i < n; ++i) {
      trajectory_diameter_[grains.id[i]] = 2 * grains.radius[i];
      // wall grains: the bottom wall (or base) at or below the middle of the walls, the top above
      if (i >= counted) trajectory_kind_[grains.id[i]] = grains.y[i] <= 0.5 * (lo + hi) ? 1 : 2;
    }
  }
  trajectory_t_.push_back(t);
  trajectory_height_.push_back(grid.periodic ? grid.width * grid.count : 0.0);
  const std::size_t base = trajectory_x_.size();
  for (auto* v : {&trajectory_x_, &trajectory_y_, &trajectory_vx_, &trajectory_vy_, &trajectory_omega_}) v->resize(base + n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t id = base + grains.id[i];
    trajectory_x_[id] = grains.x[i];
    trajectory_y_[id] = grains.y[i] - y_origin;
    trajectory_vx_[id] = grains.vx[i];
    trajectory_vy_[id] = grains.vy[i];
    trajectory_omega_[id] = grains.omega[i];
  }
}

void FlowMeasurement::enable_cage_events(std::size_t grains, double cage_radius) {
  cage_events_ = true;
  cages_ = CageTracker(grains, plan_.strips, cage_radius, double(sample_every_) * plan_.dt);
}

void FlowMeasurement::enable_trajectory(double every, std::size_t grains) {
  trajectory_every_ = std::max<std::int64_t>(1, std::llround(every / (double(sample_every_) * plan_.dt)));
  trajectory_grains_ = std::int64_t(grains);
}

void FlowMeasurement::add_msd(std::int64_t k, const std::vector<double>& y_by_id, const std::vector<int>& strip_by_id) {
  msd_.process(k, y_by_id, strip_by_id);
}

void FlowMeasurement::finish(RunData& data, const StripGrid& mean_grid, std::optional<double> velocity_jump,
                             bool bulk, const std::vector<double>& max_displacement,
                             std::vector<std::string>& warnings) const {
  data.profiles = profiles_.profiles(mean_grid, velocity_jump, plan_.shear_rate_strips);
  if (bulk) data.bulk = profiles_.bulk();
  data.msd = msd_.table();

  const std::size_t lags = data.msd.t.size();
  const double max_trusted_lag = trusted_lag(plan_);
  ProfileColumn diff, diffusive, caged, alpha_min, t_min, t_max, onset_time, onset_strain, trusted;
  data.msd.alpha.assign(data.msd.value.size(), std::numeric_limits<double>::quiet_NaN());
  data.msd.alpha_err = data.msd.alpha;
  const auto& shear_col = data.profiles.columns.at("shear_rate");
  for (int s = 0; s < plan_.strips; ++s) {
    std::vector<double> curve(data.msd.value.begin() + std::ptrdiff_t(std::size_t(s) * lags),
                              data.msd.value.begin() + std::ptrdiff_t(std::size_t(s + 1) * lags));
    std::vector<std::vector<double>> groups;
    for (int g = 0; g < msd_.groups(); ++g) groups.push_back(msd_.group_curve(g, s));
    DiffusivityCriteria c;
    c.max_trusted_lag = max_trusted_lag;
    c.shear_rate = std::fabs(shear_col.value[std::size_t(s)]);
    c.caging_alpha = plan_.caging_alpha;
    if (!max_displacement.empty()) c.max_displacement = max_displacement[std::size_t(s)];
    const DiffusivityFit fit = fit_diffusivity(data.msd.t, curve, groups, c);
    // samples per lag: the first lag's, which every origin serves (the longest lags have fewer)
    const std::int64_t count = lags ? data.msd.count[std::size_t(s) * lags] : 0;
    const bool estimate = fit.estimated();  // else NaN, rather than a number that looks like one
    const double nan = std::numeric_limits<double>::quiet_NaN();
    diff.value.push_back(estimate ? fit.value : nan), diff.err.push_back(estimate ? fit.err : nan);
    diff.count.push_back(count);
    diffusive.value.push_back(estimate ? 1 : 0), diffusive.err.push_back(0), diffusive.count.push_back(count);
    caged.value.push_back(fit.caged ? 1 : 0), caged.err.push_back(0), caged.count.push_back(count);
    alpha_min.value.push_back(fit.alpha_min), alpha_min.err.push_back(fit.alpha_min_err), alpha_min.count.push_back(count);
    onset_time.value.push_back(fit.onset_time), onset_time.err.push_back(0), onset_time.count.push_back(count);
    onset_strain.value.push_back(fit.onset_time * c.shear_rate), onset_strain.err.push_back(0);
    onset_strain.count.push_back(count);
    trusted.value.push_back(fit.trusted_until), trusted.err.push_back(0), trusted.count.push_back(count);
    std::copy(fit.alpha.begin(), fit.alpha.end(), data.msd.alpha.begin() + std::ptrdiff_t(std::size_t(s) * lags));
    std::copy(fit.alpha_err.begin(), fit.alpha_err.end(), data.msd.alpha_err.begin() + std::ptrdiff_t(std::size_t(s) * lags));
    // the window of the reported fit: NaN (and no lags) where none is reported, as for the bulk
    const int lags_fitted = estimate ? fit.lags_used : 0;
    t_min.value.push_back(estimate ? fit.t_min : nan), t_min.err.push_back(0), t_min.count.push_back(lags_fitted);
    t_max.value.push_back(estimate ? fit.t_max : nan), t_max.err.push_back(0), t_max.count.push_back(lags_fitted);
  }
  data.profiles.columns["diffusivity"] = diff;
  data.profiles.columns["diffusive"] = diffusive;
  if (cage_events_) {
    data.profiles.columns["cage_escape_rate"] = cages_.rate();
    for (const CageEvent& e : cages_.events()) {
      data.event_t.push_back(e.t);
      data.event_y.push_back(e.y);
      data.event_grain.push_back(e.grain);
    }
  }
  data.trajectory_t = trajectory_t_;
  data.trajectory_x = trajectory_x_;
  data.trajectory_y = trajectory_y_;
  data.trajectory_vx = trajectory_vx_;
  data.trajectory_vy = trajectory_vy_;
  data.trajectory_omega = trajectory_omega_;
  data.trajectory_height = trajectory_height_;
  data.trajectory_diameter = trajectory_diameter_;
  data.trajectory_kind = trajectory_kind_;
  data.trajectory_grains = trajectory_grains_;
  data.trajectory_length = plan_.length;
  data.profiles.columns["caged"] = caged;
  data.profiles.columns["alpha_min"] = alpha_min;
  data.profiles.columns["diffusivity_t_min"] = t_min;
  data.profiles.columns["diffusivity_t_max"] = t_max;
  data.profiles.columns["diffusion_onset_time"] = onset_time;
  data.profiles.columns["diffusion_onset_strain"] = onset_strain;
  data.profiles.columns["msd_trusted_until"] = trusted;
  if (!bulk) return;

  std::vector<std::vector<double>> bulk_groups;
  for (int g = 0; g < msd_.groups(); ++g) bulk_groups.push_back(msd_.group_curve(g, -1));
  DiffusivityCriteria bulk_criteria;
  bulk_criteria.max_trusted_lag = max_trusted_lag;
  bulk_criteria.shear_rate = std::fabs(data.bulk["shear_rate"].value);
  bulk_criteria.caging_alpha = plan_.caging_alpha;
  const DiffusivityFit bulk_fit = fit_diffusivity(data.msd.t, data.msd.bulk_value, bulk_groups, bulk_criteria);
  // as for the strips, NaN where there is no estimate: the value, its error and the window
  const bool estimate = bulk_fit.estimated();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  data.bulk["diffusivity"] = estimate ? ScalarWithError{bulk_fit.value, bulk_fit.err} : ScalarWithError{nan, nan};
  data.bulk["alpha_min"] = {bulk_fit.alpha_min, bulk_fit.alpha_min_err};
  data.bulk["diffusion_onset_strain"] = {bulk_fit.onset_time * bulk_criteria.shear_rate, 0};
  data.diffusivity_window = {{"t_min", estimate ? bulk_fit.t_min : nan}, {"t_max", estimate ? bulk_fit.t_max : nan}};
  if (!estimate) {
    std::ostringstream o;
    o << "the bulk MSD has no diffusive window" << (bulk_fit.diffusive ? " with a positive fit" : "")
      << " within its trusted lags (to " << std::setprecision(3) << bulk_fit.trusted_until
      << " t_i, a tenth of the measurement, a strain of " << bulk_fit.trusted_until * bulk_criteria.shear_rate
      << "): no diffusivity; run longer";
    warnings.push_back(o.str());
  }
}

}  // namespace nlgran::dem

#include "continuum/predict.h"

#include <algorithm>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "continuum/fluidity_steady.h"
#include "continuum/model.h"
#include "continuum/scaling_model.h"
#include "core/error.h"
#include "core/statistics.h"

namespace nlgran::continuum {

Model model_from_name(const std::string& name) { return model_spec(name).name; }

std::vector<Model> models_from_names(const std::vector<std::string>& names) {
  std::vector<Model> out;
  for (const auto& n : names.empty() ? all_model_names() : names) {
    const Model m = model_from_name(n);
    if (std::find(out.begin(), out.end(), m) != out.end())
      throw std::invalid_argument("model '" + n + "' is listed twice");
    out.push_back(m);
  }
  return out;
}

std::string model_list() {
  std::string s;
  for (const auto& n : all_model_names()) s += (s.empty() ? "" : ",") + n;
  return s;
}

const std::vector<std::string>& all_model_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ModelSpec* s : model_specs()) v.push_back(s->name);
    return v;
  }();
  return names;
}

namespace {

void record_parameters(ModelPrediction& out, const ModelSpec& spec, const ModelParams& p) {
  out.parameters["mu_s"] = p.mu_s;
  out.text_parameters["local_law"] = p.local_law;
  if (p.local_law == "jop") {
    out.parameters["mu_2"] = p.mu_2;
    out.parameters["I_0"] = p.I_0;
  } else {
    out.parameters["b"] = p.b;
  }
  out.parameters["diffusivity_coefficient"] = p.diffusivity_coefficient;
  for (const std::string& key : spec.keys) {
    if (key == "wall_bc") out.text_parameters["wall_bc"] = p.wall_bc;
    else out.parameters[key] = model_parameter(p, key);
  }
}

double flow_rate(const std::vector<double>& y, const std::vector<double>& shear_rate) {
  double q = 0;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) q += 0.5 * (shear_rate[i] + shear_rate[i + 1]) * (y[i + 1] - y[i]);
  return q;
}

}  // namespace

ModelPrediction predict_on_stress(const Model& model, const Grid& grid, const StressProfile& stress, const ModelParams& p,
                                  const std::string& mode, const PredictOptions& opt, const std::vector<double>* dv) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = grid.nodes();
  if (stress.size() != n) throw std::invalid_argument("stress profile and grid differ in size");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(stress.mu[i]) || !(stress.pressure[i] > 0) || !std::isfinite(stress.pressure[i]))
      throw std::invalid_argument("stress at y = " + std::to_string(stress.y[i]) +
                                  ": mu must be finite and the pressure finite and > 0");
  ModelPrediction out;
  out.model = model;
  out.mode = mode;
  out.y = grid.y();
  out.mu = stress.mu;
  out.pressure = stress.pressure;
  out.shear_rate.assign(n, 0.0);
  out.inertial_number.assign(n, 0.0);
  const ModelSpec& spec = model_spec(model);
  record_parameters(out, spec, p);
  const LocalLaw law = local_law_of(p);
  spec.solve(ModelContext{grid, stress, p, law, opt}, out);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(out.shear_rate[i]) || out.shear_rate[i] < 0) {
      out.converged = false;
      out.status = "failed: non-finite or negative shear rate at y = " + std::to_string(out.y[i]);
    }
  out.vx.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    out.vx[i] = out.vx[i - 1] + 0.5 * (stress.shear_sign[i - 1] * out.shear_rate[i - 1] +
                                       stress.shear_sign[i] * out.shear_rate[i]) * (out.y[i] - out.y[i - 1]);
  out.diffusivity.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.diffusivity[i] = p.diffusivity_coefficient * out.shear_rate[i];
  if (dv) {
    out.diffusivity_dv.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      out.diffusivity_dv[i] = law.above_yield(stress.mu[i]) ? 0.1 * (*dv)[i] : out.diffusivity[i];
  }
  out.runtime_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

ModelPrediction timed_prediction(const std::function<ModelPrediction()>& predict) {
  constexpr double kRepeatBelow = 10e-3, kRepeatFor = 2e-3;
  constexpr int kMinRepeats = 5, kMaxRepeats = 200;
  ModelPrediction out = predict();
  out.first_runtime_seconds = out.runtime_seconds;
  out.runtime_repeats = 0;
  if (out.first_runtime_seconds >= kRepeatBelow) return out;
  std::vector<double> times;
  double spent = 0;
  while (int(times.size()) < kMaxRepeats && (int(times.size()) < kMinRepeats || spent < kRepeatFor)) {
    times.push_back(predict().runtime_seconds);
    spent += times.back();
  }
  out.runtime_seconds = median(times);
  out.runtime_repeats = int(times.size());
  return out;
}

ModelPrediction predict_plane_shear_gravity(const Model& model, const Grid& grid, double phi, double gravity,
                                            double wall_velocity, const ModelParams& p, const PredictOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  if (!(wall_velocity > 0) || !std::isfinite(wall_velocity))
    throw std::invalid_argument("wall velocity must be finite and > 0");
  // Yield is first reached at the top (lowest pressure, 1): flow starts for tau > mu_s.
  const double tau_yield = p.mu_s;
  int evaluations = 0;
  ModelPrediction last;
  PredictOptions inner = opt;
  inner.transient_times.clear();  // recorded once, at the root
  // local and ngf: a lean evaluation of the flow rate that reuses its buffers (the root finding
  // calls it 10-20 times); the other models go through predict_on_stress.
  StressProfile stress;
  SteadyFluiditySolver steady;
  FluidityResult fluidity;
  std::vector<double> shear_rate;
  const FluidityParams fp = fluidity_params(p);
  const WallCondition wall = WallCondition::from_key(p.wall_bc);
  const LocalLaw law = local_law_of(p);
  auto flow_at = [&](double tau) {
    plane_shear_gravity_statics(grid, phi, gravity, tau, stress);
    const std::size_t n = grid.nodes();
    shear_rate.resize(n);
    if (model == "local") {
      for (std::size_t i = 0; i < n; ++i) shear_rate[i] = law.inertial_number(stress.mu[i]) * std::sqrt(stress.pressure[i]);
    } else {
      steady.solve(grid, stress, fp, {wall, wall}, fluidity);
      for (std::size_t i = 0; i < n; ++i) shear_rate[i] = stress.mu[i] * fluidity.fluidity[i];
    }
    return flow_rate(grid.y(), shear_rate);
  };
  const bool lean = model == "local" || model == "ngf";
  const bool warm = model_spec(model).warm_start;
  auto solve = [&](double log_excess) {
    const double tau = tau_yield + std::exp(log_excess);
    ++evaluations;
    double q = 0;
    if (lean) {
      q = flow_at(tau);
    } else {
      last = predict_on_stress(model, grid, plane_shear_gravity_statics(grid, phi, gravity, tau), p, "scene-stress",
                               inner);
      q = flow_rate(last.y, last.shear_rate);
      if (warm && last.converged && q > 0) inner.start = last.inertial_number;  // the next tau starts here
    }
    return q > 0 ? std::log(q / wall_velocity) : -std::numeric_limits<double>::infinity();
  };
  // The full prediction at the root (or at the last point tried).
  auto finish = [&](double log_excess) {
    const double tau = tau_yield + std::exp(log_excess);
    PredictOptions final_options = opt;
    if (warm) final_options.start = inner.start;
    last = predict_on_stress(model, grid, plane_shear_gravity_statics(grid, phi, gravity, tau), p, "scene-stress",
                             final_options);
    last.parameters["wall_shear_stress"] = tau;
    const double q = flow_rate(last.y, last.shear_rate);
    return q > 0 ? std::log(q / wall_velocity) : -std::numeric_limits<double>::infinity();
  };
  // Bracket in u = log(tau - mu_s).
  double u_lo = std::log(0.01 * std::max(tau_yield, 1e-3)), u_hi = u_lo;
  double f_lo = solve(u_lo), f_hi = f_lo;
  int guard = 0;
  while (f_lo > 0 && guard++ < 200) u_hi = u_lo, f_hi = f_lo, u_lo -= 2.0, f_lo = solve(u_lo);
  guard = 0;
  while (f_hi < 0 && guard++ < 200) u_lo = u_hi, f_lo = f_hi, u_hi += 1.0, f_hi = solve(u_hi);
  if (f_lo > 0) {
    // Even at the onset of yield at the top the model flows faster than v_w: it has a minimum
    // flow (the scaling description's sub-yield creep does not vanish with the top layer).
    finish(u_lo);
    last.converged = false;
    last.status = "no solution: at yield the model already gives integral shear rate dy = " +
                  std::to_string(std::exp(f_lo) * wall_velocity) + " > wall velocity";
    last.parameters["wall_velocity"] = wall_velocity;
    last.runtime_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return last;
  }
  if (!(f_hi >= 0))
    throw std::invalid_argument("PSG: no wall shear stress gives wall velocity " + std::to_string(wall_velocity));
  // Illinois regula falsi, bisecting while the lower end has no flow (f = -inf).
  double u = u_hi, f = f_hi;
  int side = 0;
  for (int it = 0; it < 200 && std::fabs(f) > 1e-12 && u_hi - u_lo > 1e-15 * std::max(1.0, std::fabs(u_hi)); ++it) {
    if (std::isfinite(f_lo)) u = (u_lo * f_hi - u_hi * f_lo) / (f_hi - f_lo);
    else u = 0.5 * (u_lo + u_hi);
    f = solve(u);
    if (f < 0) {
      u_lo = u, f_lo = f;
      if (side == -1 && std::isfinite(f_hi)) f_hi *= 0.5;
      side = -1;
    } else {
      u_hi = u, f_hi = f;
      if (side == 1 && std::isfinite(f_lo)) f_lo *= 0.5;
      side = 1;
    }
  }
  if (std::isnan(u)) throw std::runtime_error("PSG root finding produced NaN");
  f = finish(u);
  last.stats["tau_iterations"] = evaluations;
  last.stats["wall_velocity_residual"] = std::expm1(f);  // relative error of integral shear rate dy
  last.parameters["wall_velocity"] = wall_velocity;
  last.parameters["gravity"] = gravity;
  last.parameters["phi"] = phi;
  if (std::fabs(f) > 1e-6) {
    last.converged = false;
    last.status = "wall shear stress not converged: relative wall-velocity error " + std::to_string(std::expm1(f));
  }
  last.runtime_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return last;
}

ModelPrediction predict_from_scene(const Model& model, const Scene& scene, int cells, const PredictOptions& opt) {
  const Grid grid = Grid::uniform(0.0, scene.box.height, cells);
  const ModelParams& p = scene.model;
  switch (scene.geometry) {
    case Geometry::plane_shear: {
      auto out = predict_on_stress(model, grid, plane_shear_statics(grid, local_law_of(p).mu(scene.drive.inertial_number)),
                                   p, "scene-stress", opt);
      out.parameters["inertial_number_imposed"] = scene.drive.inertial_number;
      return out;
    }
    case Geometry::poiseuille: {
      auto out = predict_on_stress(model, grid, poiseuille_statics(grid, p.phi, scene.drive.gravity), p,
                                   "scene-stress", opt);
      out.parameters["gravity"] = scene.drive.gravity;
      out.parameters["phi"] = p.phi;
      return out;
    }
    case Geometry::plane_shear_gravity:
      return predict_plane_shear_gravity(model, grid, p.phi, scene.drive.gravity, scene.drive.wall_velocity, p, opt);
    case Geometry::inclined_plane: {
      ModelParams q = p;
      q.free_surface = true;
      auto out = predict_on_stress(model, grid, inclined_plane_statics(grid, p.phi, scene.drive.angle), q,
                                   "scene-stress", opt);
      out.parameters["angle"] = scene.drive.angle;
      out.parameters["phi"] = p.phi;
      out.text_parameters["surface_bc"] = p.surface_bc;
      return out;
    }
  }
  throw std::logic_error("unknown geometry");
}

}  // namespace nlgran::continuum

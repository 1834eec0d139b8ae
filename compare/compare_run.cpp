#include "compare/compare_run.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "continuum/model.h"
#include "continuum/predict.h"
#include "continuum/run_stress.h"

namespace nlgran::compare {

namespace {
double median_relative_error(const ProfileTable& p, const std::string& name, const ScoreOptions& o) {
  std::vector<double> r;
  const auto& c = p.columns.at(name);
  for (std::size_t k : scored_strips(p, o))
    if (c.value[k] > 0 && k < c.err.size()) r.push_back(c.err[k] / c.value[k]);
  return median(r);
}
}  // namespace

CompareResult compare_run(const RunData& run, const Scene& scene, const std::vector<std::string>& models,
                          bool with_statics, int cells, double wall_margin) {
  const ProfileTable& dem = run.profiles;
  if (dem.y.empty()) throw std::invalid_argument("missing dataset /profiles/y");
  for (const char* key : {"mu", "inertial_number", "diffusivity", "sigma_xy", "sigma_yy", "shear_rate", "dv", "caged"})
    if (!dem.columns.count(key)) throw std::invalid_argument(std::string("missing dataset /profiles/") + key);
  for (const char* key : {"inertial_number", "diffusivity"})  // the scores are weighted by these
    if (dem.columns.at(key).err.size() != dem.y.size())
      throw std::invalid_argument(std::string("missing dataset /profiles/") + key + "_err");
  CompareResult out;
  out.options.mu_s = scene.model.mu_s;
  out.options.wall_margin = wall_margin;
  out.options.walled = scene.geometry != Geometry::plane_shear;
  const continuum::RunStress rs = continuum::stress_of_run(dem, out.options.walled, cells);
  for (const auto& name : models) {
    const continuum::Model m = continuum::model_from_name(name);
    out.predictions.push_back(continuum::timed_prediction([&] {
      return continuum::predict_on_stress(m, rs.grid, rs.stress, scene.model, "dem-stress", {},
                                          rs.dv.empty() ? nullptr : &rs.dv);
    }));
    out.scores.push_back(score_model(dem, out.predictions.back(), out.options));
    if (with_statics) {
      ModelPrediction s = continuum::timed_prediction([&] { return continuum::predict_from_scene(m, scene, cells); });
      s.model += "@scene";
      out.scores.push_back(score_model(dem, s, out.options));
      out.scores.back().mode = "scene-stress";
      out.predictions.push_back(std::move(s));
    }
  }
  out.dem.wall_seconds = run.stats.wall_seconds;
  out.dem.simulated_time = run.stats.simulated_time;
  out.dem.measured_time = run.stats.measured_time;
  out.dem.grains = run.stats.grains;
  out.dem.I_rel_err = median_relative_error(dem, "inertial_number", out.options);
  out.dem.D_rel_err = median_relative_error(dem, "diffusivity", out.options);
  out.checks = paper_checks(dem, out.options);
  if (out.options.walled) {
    out.scaling = fit_scaling(dem, scene.model, out.options);
    ModelParams fitted = scene.model;
    std::vector<std::string> refit;
    for (const continuum::ModelSpec* spec : continuum::model_specs()) {
      if (!spec->fitted) continue;
      out.fits.push_back({spec->name, spec->fitted, fit_model_parameter(dem, rs, scene.model, *spec, out.options)});
      if (out.fits.back().fit.ok) continuum::model_parameter(fitted, spec->fitted) = out.fits.back().fit.value;
      refit.push_back(spec->name);
    }
    if (out.scaling.A_s.ok) fitted.scaling_A = out.scaling.A_s.value, fitted.scaling_B = out.scaling.B_s.value;
    refit.push_back("scaling");
    for (const auto& m : refit) {
      ModelPrediction p =
          continuum::timed_prediction([&] { return continuum::predict_on_stress(m, rs.grid, rs.stress, fitted, "dem-stress"); });
      p.model += "@fitted";
      out.fitted_scores.push_back(score_model(dem, p, out.options));
      out.predictions.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace nlgran::compare

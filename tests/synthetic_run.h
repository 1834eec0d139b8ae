#pragma once
// A synthetic PSG run for the compare and study tests: strips of width 1 over a flow of height 30
// (G = 0.019) carrying the statics of a model's prediction for the scene, its I and D with 5%
// log-normal noise and 5% error bars.
#include <cmath>
#include <random>
#include <string>

#include "continuum/predict.h"
#include "core/run_data.h"
#include "core/scene.h"

namespace nlgran::testing {

inline Scene psg_scene(double A, double nu = 0.64, double wall_velocity = 0.316) {
  Scene scene;
  scene.model.nu = nu;
  scene.geometry = Geometry::plane_shear_gravity;
  scene.box.height = 30;
  scene.drive.gravity = 0.019;
  scene.drive.wall_velocity = wall_velocity;
  scene.model.A = A;
  return scene;
}

// Strips of width 1 over a PSG flow of height 30 carrying the statics of the prediction of
// `model` for `scene`; I and D of that prediction with 5% log-normal noise and 5% error bars.
inline RunData synthetic_psg_run(const Scene& scene, const std::string& model, std::uint64_t seed) {
  const ModelPrediction truth = continuum::predict_from_scene(model, scene, 3000);
  const double tau = truth.parameters.at("wall_shear_stress");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  RunData run;
  auto& p = run.profiles;
  auto at = [&](const std::vector<double>& v, double y) {
    const std::size_t k = std::size_t(std::lround(y / 0.01));
    return v[k];
  };
  for (int k = 0; k < 30; ++k) {
    const double y = k + 0.5;
    p.y.push_back(y);
    const double syy = 1 + scene.model.phi * 0.019 * (30 - y);
    const double I = at(truth.inertial_number, y) * std::exp(noise(rng));
    const double D = at(truth.diffusivity, y) * std::exp(noise(rng));
    auto put = [&](const char* name, double v, double e) {
      p.columns[name].value.push_back(v);
      p.columns[name].err.push_back(e);
      p.columns[name].count.push_back(1000);
    };
    put("sigma_xy", -tau, 1e-4);
    put("sigma_yy", syy, 1e-4);
    put("mu", tau / syy, 1e-4);
    put("inertial_number", I, 0.05 * I);
    put("diffusivity", D, 0.05 * D);
    put("shear_rate", I * std::sqrt(syy), 0.05 * I);
    put("dv", 0.1 * std::sqrt(I), 0.001);
    put("caged", 0, 0);
  }
  run.stats.wall_seconds = 10;
  run.stats.simulated_time = 1000;
  return run;
}

}  // namespace nlgran::testing

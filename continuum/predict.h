#pragma once
// One entry point for every continuum model (each one file under continuum/models/, listed in
// continuum/model.h's registry): from a stress profile on a grid to the profiles of a prediction
// (shear rate, I, vx, D, fluidity), with status, solver statistics, parameters and run time.
//   shear rate = mu g (ngf models) or I sqrt(P) (local, scaling, gradient); I = shear rate d sqrt(rho / P);
//   vx(y) = integral from the bottom wall of the signed shear rate (trapezoid), vx(bottom) = 0;
//   D = k_D d^2 shear rate; with dv known, also 0.1 dv d above yield (k_D d^2 shear rate below).
// Units: d = rho = P_w = 1.
#include <functional>
#include <string>
#include <vector>

#include "continuum/fluidity_dynamic.h"
#include "continuum/grid.h"
#include "continuum/stress_profile.h"
#include "core/prediction_data.h"
#include "core/scene.h"

namespace nlgran::continuum {

/// A model by its registry name ("local", "ngf", "ngf-dynamic", "scaling", "gradient").
using Model = std::string;

/// The name checked against the registry; throws std::invalid_argument naming the allowed ones.
Model model_from_name(const std::string& name);
inline const std::string& model_name(const Model& m) { return m; }
const std::vector<std::string>& all_model_names();
/// "local,ngf,...": the registry's names for help texts.
std::string model_list();
/// Names checked; an empty list means all. Throws std::invalid_argument on an unknown or repeated name.
std::vector<Model> models_from_names(const std::vector<std::string>& names);

struct PredictOptions {
  std::vector<double> transient_times;  ///< ngf-dynamic: record g(t) at these t (t_i); empty = off
  DynamicOptions dynamic;
  /// A start for a model with ModelSpec::warm_start: I on the grid's nodes, e.g. a nearby
  /// solution; empty = the model's own start.
  std::vector<double> start;
};

/// The model on a stress profile given at the grid's nodes. `dv` (optional, same nodes) adds
/// diffusivity_dv. `mode` is recorded ("dem-stress" or "scene-stress").
ModelPrediction predict_on_stress(const Model& model, const Grid& grid, const StressProfile& stress, const ModelParams& params,
                                  const std::string& mode, const PredictOptions& options = {},
                                  const std::vector<double>* dv = nullptr);

/// PSG from the scene alone: sigma_yy = 1 + phi G (H - y), the shear stress tau uniform and
/// unknown, fixed by  integral_0^H shear rate dy = v_w. Solved by safeguarded root finding on
/// log(tau - mu_s) around the model solves (each is one linear solve for local and ngf).
/// Stats: tau_iterations, wall_velocity_residual; parameter wall_shear_stress.
ModelPrediction predict_plane_shear_gravity(const Model& model, const Grid& grid, double phi, double gravity,
                                            double wall_velocity, const ModelParams& params,
                                            const PredictOptions& options = {});

/// `predict()` once for the result, timed as a user's repeated or in-process use of the model
/// sees it: when that call took under 10 ms, it is repeated (at least 5 times and for 2 ms, at
/// most 200 times) and runtime_seconds becomes the median of the repeats' own runtime_seconds
/// (runtime_repeats of them). The first call keeps its time in first_runtime_seconds: in a fresh
/// process it also pays for every page of memory and code it touches first (one page fault
/// cost 11 us on the 2-core VM this was measured on), which made a model's recorded time depend
/// on the order the models ran in. A slower first call is not repeated (runtime_repeats 0).
ModelPrediction timed_prediction(const std::function<ModelPrediction()>& predict);

/// The scene's statics for any geometry (PS: uniform mu = mu_s + b I), on a uniform grid of
/// `cells` over [0, H].
ModelPrediction predict_from_scene(const Model& model, const Scene& scene, int cells, const PredictOptions& options = {});

}  // namespace nlgran::continuum

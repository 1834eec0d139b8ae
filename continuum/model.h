#pragma once
// A continuum model is one file under continuum/models/ defining a ModelSpec and one row in
// continuum/models/registry.cpp. The spec names the model, lists the [model] scene keys it reads
// (beyond the local law's, which every model uses), the parameter compare fits on walled runs,
// and its solve: from the stress at the grid's nodes to the shear rate and I (and its fluidity,
// status, solver statistics, transient). predict_on_stress (predict.h) does the rest for every
// model: the input checks, the parameters recorded, vx, D, run time.
#include <string>
#include <vector>

#include "continuum/fluidity_steady.h"
#include "continuum/grid.h"
#include "continuum/local_law.h"
#include "continuum/stress_profile.h"
#include "core/prediction_data.h"
#include "core/scene.h"

namespace nlgran::continuum {

struct PredictOptions;

struct ModelContext {
  const Grid& grid;
  const StressProfile& stress;
  const ModelParams& params;
  const LocalLaw& law;
  const PredictOptions& options;
};

struct ModelSpec {
  const char* name;
  const char* summary;            ///< one line: the equation (for help and docs)
  std::vector<std::string> keys;  ///< [model] keys it reads besides the local law's (recorded as parameters)
  const char* fitted = nullptr;   ///< the key compare fits on each walled run (A, nu), or none
  double fit_lo = 0, fit_hi = 0;  ///< the range its fit scans (log-uniformly)
  /// Fill out.shear_rate and out.inertial_number (sized to the grid) and, where the model has
  /// them, out.fluidity, out.status, out.converged, out.stats, out.transient.
  void (*solve)(const ModelContext& context, ModelPrediction& out);
  /// Its solve can start from a nearby I (PredictOptions::start): root finding over a parameter
  /// (PSG's wall shear stress) passes the last solution's inertial_number on.
  bool warm_start = false;
};

/// Every model, in the order of the registry.
const std::vector<const ModelSpec*>& model_specs();
/// The model called `name`; std::invalid_argument naming the allowed ones.
const ModelSpec& model_spec(const std::string& name);

/// The local law of a scene's [model] keys.
LocalLaw local_law_of(const ModelParams& p);
/// A numeric [model] key by name ("A", "nu", ...); std::invalid_argument for an unknown one.
double model_parameter(const ModelParams& p, const std::string& key);
double& model_parameter(ModelParams& p, const std::string& key);
/// A solver's status and statistics (FluidityResult, FieldSolve) into a prediction.
template <class Result>
void take_solver_stats(const Result& r, ModelPrediction& out) {
  out.status = r.status;
  out.converged = r.converged;
  out.stats["steps"] = r.steps;
  out.stats["newton_iterations"] = r.newton_iterations;
  out.stats["jacobian_evaluations"] = r.jacobian_evaluations;
  out.stats["residual_evaluations"] = r.residual_evaluations;
  out.stats["residual"] = r.residual;
}

/// The fluidity models' result into a prediction: g, shear rate = mu g, I = shear rate / sqrt(P)
/// (continuum/models/ngf.cpp; ngf-dynamic uses it too). Takes r's fluidity (moved, not copied).
void take_fluidity(const ModelContext& c, FluidityResult&& r, ModelPrediction& out);

/// The fluidity models' parameters and wall conditions from the [model] keys.
inline FluidityParams fluidity_params(const ModelParams& p) { return {local_law_of(p), p.A, p.t0}; }
/// Both walls wall_bc; on an inclined plane (free_surface) the top is surface_bc.
inline WallConditions wall_conditions(const ModelParams& p) {
  const WallCondition w = WallCondition::from_key(p.wall_bc);
  return {w, p.free_surface ? WallCondition::from_key(p.surface_bc) : w};
}

}  // namespace nlgran::continuum

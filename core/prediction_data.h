#pragma once
// What a continuum model predicts for one flow, as plain tables: the content of a prediction
// file (docs/reference.md, "Prediction file"). Profiles are on the model's grid nodes, y from the
// bottom wall line. Units: d = rho = P_w = 1 (t_i = 1).
#include <map>
#include <string>
#include <vector>

namespace nlgran {

struct ModelPrediction {
  std::string model;  ///< local | ngf | ngf-dynamic | scaling
  std::string mode;   ///< dem-stress | scene-stress
  std::vector<double> y, mu, pressure, shear_rate, inertial_number, vx, diffusivity;
  std::vector<double> fluidity;        ///< g = shear rate / mu (ngf, ngf-dynamic)
  std::vector<double> diffusivity_dv;  ///< 0.1 dv d above yield, k_D d^2 shear rate below (when dv is known)
  std::string status = "ok";
  bool converged = true;
  std::map<std::string, double> stats;       ///< solver statistics: steps, newton_iterations, residual, ...
  std::map<std::string, double> parameters;  ///< every number the model used
  std::map<std::string, std::string> text_parameters;
  double runtime_seconds = 0;        ///< one prediction in a warm process: median of the repeats (see below)
  double first_runtime_seconds = 0;  ///< the first call's, which also pays for first-touched memory and code
  int runtime_repeats = 0;           ///< repeats behind runtime_seconds; 0: the first call's time
  struct Transient {
    std::vector<double> t;         ///< t_i
    std::vector<double> fluidity;  ///< [time * nodes + node]
  } transient;
};

/// One row of an error-against-run-time study: a model on one grid.
struct ConvergenceRow {
  std::string model;
  int grid = 0;
  double runtime_seconds = 0;
  double error = 0;  ///< max |shear rate - reference| / max |reference|
  double order = 0;  ///< log2(previous error / error); 0 on the first row of a model
  std::string reference;  ///< "analytic" or "finest grid (N)"
};

}  // namespace nlgran

#pragma once
// Fits of the continuum models' free parameters to a walled DEM run (docs/reference.md, "Compare
// and report"), on the run's own stress:
//   the parameter a model's spec names (ngf: A, gradient: nu): 1D minimisation of the weighted
//     chi^2 of log10 I over the scored strips (scan of its log over the spec's range, then golden
//     section); error from the curvature of chi^2, scaled by sqrt(chi^2 / dof).
//   A_s, B_s of the scaling description: Levenberg-Marquardt (Eigen) on log A_s, log B_s over the
//     scored sub-yield strips; errors from (J^T J)^-1 chi^2 / dof.
// mu_s and b come from PS runs (dem/local_law_fit.h, `nlgran fit-local`).
#include <string>
#include <vector>

#include "compare/score.h"
#include "continuum/model.h"
#include "continuum/run_stress.h"
#include "core/scene.h"

namespace nlgran::compare {

struct ParameterFit {
  double value = 0, err = 0;
  double chi2_per_dof = 0;
  int points = 0;
  bool ok = false;
  std::string status;
};

struct ScalingFit {
  ParameterFit A_s, B_s;
};

/// The fit of `spec.fitted` (a model with a fitted parameter).
ParameterFit fit_model_parameter(const ProfileTable& dem, const continuum::RunStress& stress, const ModelParams& params,
                                 const continuum::ModelSpec& spec, const ScoreOptions& options);

ScalingFit fit_scaling(const ProfileTable& dem, const ModelParams& params, const ScoreOptions& options);

/// One run of a pooled fit: its profiles, its stress on the model grid (not needed by the scaling
/// fit) and its scoring options (wall margin, mu_s).
struct FitRun {
  const ProfileTable* dem;
  const continuum::RunStress* stress;
  ScoreOptions options;
};

/// One value of the parameter for several runs: the sum of their chi^2 minimised (the study's
/// fits over all walled flows, and leave-one-out scores).
ParameterFit fit_model_parameter_pooled(const std::vector<FitRun>& runs, const ModelParams& params,
                                        const continuum::ModelSpec& spec);
ScalingFit fit_scaling_pooled(const std::vector<FitRun>& runs, const ModelParams& params);

}  // namespace nlgran::compare

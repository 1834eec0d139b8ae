#pragma once
// Scores of a continuum model against a DEM run (docs/reference.md, "Compare and report"): over the
// strips more than `wall_margin` from either wall (walled flows; PS: all strips), the RMS of
// log10(model / DEM) for I and for D, weighted by the DEM error bars (weight 1 / sigma_log^2,
// sigma_log = err / (value ln 10), relative errors floored at 1%), separately above and below yield
// (DEM mu against mu_s) and together. Strips where the DEM value is not positive are skipped; a
// model value <= 0 where the DEM flows counts as 1e-10 (a model that predicts no flow there gets a
// large, finite error) and is counted in `zero_strips`. Model profiles are interpolated linearly
// onto the strip centres.
#include <string>
#include <vector>

#include "core/prediction_data.h"
#include "core/run_data.h"
#include "core/statistics.h"  // median

namespace nlgran::compare {

struct ScoreOptions {
  double mu_s = 0.26;
  double wall_margin = 2.0;  ///< d
  bool walled = true;
};

struct LogRms {
  double all = 0, below = 0, above = 0;  ///< NaN where no strip was scored
  int strips = 0, strips_below = 0, strips_above = 0;
  int zero_strips = 0;  ///< of `strips`: where the model gives no flow (<= 0 or not finite)
};

struct ModelScore {
  std::string model, mode, status;
  LogRms I, D;
  double runtime_seconds = 0;
};

/// A flowing steady state: the solve ended well (its status starts with "ok") and the model does
/// not give I <= 0 on every scored strip where the DEM flows (with no such strip, only the status
/// counts). False for a model that arrests, a field that decays to u = 0, a failed or unconverged
/// solve, whatever its status says.
bool flowing_steady_state(const ModelScore& score);

/// The strips scored (indices into the run's profiles).
std::vector<std::size_t> scored_strips(const ProfileTable& dem, const ScoreOptions& options);

/// Linear interpolation of a model profile at y (constant beyond its ends).
double model_at(const std::vector<double>& y, const std::vector<double>& value, double at);

/// Weighted log-RMS of `model_value(strip)` against the DEM column `name` (with `name`_err).
LogRms log_rms(const ProfileTable& dem, const std::string& name, const std::vector<double>& model_at_strips,
               const ScoreOptions& options);

ModelScore score_model(const ProfileTable& dem, const ModelPrediction& model, const ScoreOptions& options);

}  // namespace nlgran::compare

#pragma once
// The whole comparison of one DEM run (docs/reference.md, "Compare and report"): every model on the
// run's own stress (dem-stress) and, when asked, on the scene's statics (scene-stress); their
// scores beside their run times; the DEM's own statistical error beside its wall time; the fits of
// each model's free parameter (ngf: A, gradient: nu) and A_s, B_s (scaling); the study's checks.
#include <string>
#include <vector>

#include "compare/model_fits.h"
#include "compare/paper_checks.h"
#include "compare/score.h"
#include "core/prediction_data.h"
#include "core/run_data.h"
#include "core/scene.h"

namespace nlgran::compare {

struct DemSummary {
  double wall_seconds = 0, simulated_time = 0, measured_time = 0;
  double I_rel_err = 0, D_rel_err = 0;  ///< median relative error bars over the scored strips
  std::int64_t grains = 0;
};

struct CompareResult {
  std::vector<ModelPrediction> predictions;
  std::vector<ModelScore> scores;
  DemSummary dem;
  struct ModelFit {
    std::string model, key;  ///< e.g. ngf, A; gradient, nu
    ParameterFit fit;
  };
  std::vector<ModelFit> fits;  ///< every model's fitted parameter (walled runs)
  ScalingFit scaling;
  std::vector<ModelScore> fitted_scores;  ///< each model with its fitted parameter, scaling with fitted A_s, B_s
  /// The fit of `key` (nullptr when not fitted).
  const ParameterFit* fit(const std::string& key) const {
    for (const auto& f : fits)
      if (f.key == key) return &f.fit;
    return nullptr;
  }
  PaperChecks checks;
  ScoreOptions options;
};

/// Throws std::invalid_argument naming a missing dataset.
/// `wall_margin`: strips nearer a wall than this (d) are not scored.
CompareResult compare_run(const RunData& run, const Scene& scene, const std::vector<std::string>& models,
                          bool with_statics, int cells, double wall_margin = 2.0);

}  // namespace nlgran::compare

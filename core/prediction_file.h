#pragma once
// The prediction file (HDF5, docs/reference.md, "Prediction file"), written atomically.
//   /                attrs format = "nlgran-prediction-1", geometry, scene (TOML), version,
//                    stress_source (dem-stress | scene-stress), run (run file, if any)
//   /models/<model>  datasets y, mu, pressure, shear_rate, inertial_number, vx, diffusivity,
//                    fluidity (ngf models), diffusivity_dv (when dv was known);
//                    attrs runtime_seconds (median of warm repeats), first_runtime_seconds,
//                    runtime_repeats (absent from older files), grid, status, converged, mode, the solver statistics
//                    (stat_<name>) and every parameter used (by its scene key)
//   /models/<model>/transient   t, fluidity [time x node] (when asked)
//   /convergence     model (one string attribute per row: model_<k>), grid, runtime_seconds,
//                    error, order (when asked)
#include <string>
#include <vector>

#include "core/prediction_data.h"
#include "core/scene.h"

namespace nlgran {

inline constexpr const char* kPredictionFormat = "nlgran-prediction-1";

void write_prediction_file(const std::string& path, const Scene& scene, const std::string& stress_source,
                           const std::string& run_path, const std::vector<ModelPrediction>& models,
                           const std::vector<ConvergenceRow>& convergence);

struct PredictionFile {
  std::string geometry, stress_source;
  std::vector<ModelPrediction> models;
};

/// Read back the profiles, status and run time of each model (InputError on a malformed file).
PredictionFile read_prediction_file(const std::string& path);

}  // namespace nlgran

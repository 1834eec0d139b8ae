#pragma once
// Error against run time for a model (`nlgran predict --convergence`; docs/reference.md, "Continuum
// models"): the same flow on a sequence of grids; for each grid the run time of a prediction (its
// runtime_seconds from timed_prediction, predict.h: the median of warm repeats, as every model's)
// and the error
//   max_y |shear rate(y) - reference(y)| / max_y |reference|,
// the reference being an analytic shear rate where one exists, else the finest grid
// (interpolated linearly onto the coarser nodes); order = log2(error(N/2) / error(N)).
#include <functional>
#include <vector>

#include "core/prediction_data.h"

namespace nlgran::continuum {

using PredictOnGrid = std::function<ModelPrediction(int cells)>;
using AnalyticShearRate = std::function<double(double y)>;

/// `grids` increasing. With no analytic reference the last grid is the reference and gets no row.
std::vector<ConvergenceRow> convergence_study(const std::string& model, const PredictOnGrid& predict,
                                              const std::vector<int>& grids,
                                              const AnalyticShearRate& analytic = nullptr);

/// The run time of one solve: repeated until at least `min_seconds` have passed; the mean
/// (bench_continuum's measure, for solves that are not whole predictions).
double time_per_solve(const std::function<void()>& solve, double min_seconds = 0.02);

}  // namespace nlgran::continuum

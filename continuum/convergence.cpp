#include "continuum/convergence.h"

#include "continuum/interpolate.h"
#include "continuum/predict.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nlgran::continuum {

double time_per_solve(const std::function<void()>& solve, double min_seconds) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  int runs = 0;
  double elapsed = 0;
  do {
    solve();
    ++runs;
    elapsed = std::chrono::duration<double>(clock::now() - start).count();
  } while (elapsed < min_seconds && runs < 100000);
  return elapsed / runs;
}


std::vector<ConvergenceRow> convergence_study(const std::string& model, const PredictOnGrid& predict,
                                              const std::vector<int>& grids, const AnalyticShearRate& analytic) {
  if (grids.size() < (analytic ? 1u : 2u)) throw std::invalid_argument("convergence study: too few grids");
  ModelPrediction reference;
  std::string reference_name = "analytic";
  if (!analytic) {
    reference = predict(grids.back());
    reference_name = "finest grid (" + std::to_string(grids.back()) + " cells)";
  }
  const std::size_t rows = analytic ? grids.size() : grids.size() - 1;
  std::vector<ConvergenceRow> out;
  for (std::size_t k = 0; k < rows; ++k) {
    const ModelPrediction m = timed_prediction([&] { return predict(grids[k]); });
    ConvergenceRow row;
    row.model = model;
    row.grid = grids[k];
    row.runtime_seconds = m.runtime_seconds;
    double err = 0, scale = 0;
    for (std::size_t i = 0; i < m.y.size(); ++i) {
      const double ref = analytic ? analytic(m.y[i]) : interpolate_linear(reference.y, reference.shear_rate, m.y[i]);
      err = std::max(err, std::fabs(m.shear_rate[i] - ref));
      scale = std::max(scale, std::fabs(ref));
    }
    row.error = scale > 0 ? err / scale : err;
    row.order = (!out.empty() && row.error > 0 && out.back().error > 0)
                    ? std::log(out.back().error / row.error) / std::log(double(grids[k]) / grids[k - 1])
                    : 0.0;
    row.reference = reference_name;
    out.push_back(row);
  }
  return out;
}

}  // namespace nlgran::continuum

#include "compare/model_fits.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <cmath>
#include <limits>
#include <vector>

#include "continuum/predict.h"
#include "continuum/scaling_model.h"

namespace nlgran::compare {

namespace {
// Weighted residuals r_k = log10(model / DEM) / sigma_k of the strips in `strips` (DEM > 0).
struct WeightedLogData {
  std::vector<double> y, log_dem, sigma;
  std::vector<std::size_t> strip;
};

WeightedLogData log_data(const ProfileTable& dem, const std::string& name, const ScoreOptions& o, int side) {
  WeightedLogData d;
  const auto& c = dem.columns.at(name);
  const auto& mu = dem.columns.at("mu").value;
  for (std::size_t k : scored_strips(dem, o)) {
    const double v = c.value[k];
    if (!(v > 0) || !std::isfinite(v)) continue;
    if (side < 0 && !(mu[k] < o.mu_s)) continue;
    const double rel = std::max(c.err.size() > k && std::isfinite(c.err[k]) ? c.err[k] / v : 0.0, 0.01);
    d.y.push_back(dem.y[k]);
    d.log_dem.push_back(std::log10(v));
    d.sigma.push_back(rel / std::log(10.0));
    d.strip.push_back(k);
  }
  return d;
}
double log_or_floor(double v) { return std::log10(v > 0 && std::isfinite(v) ? v : 1e-10); }
}  // namespace

ParameterFit fit_model_parameter(const ProfileTable& dem, const continuum::RunStress& rs, const ModelParams& params,
                                 const continuum::ModelSpec& spec, const ScoreOptions& o) {
  return fit_model_parameter_pooled({{&dem, &rs, o}}, params, spec);
}

ParameterFit fit_model_parameter_pooled(const std::vector<FitRun>& runs, const ModelParams& params,
                                        const continuum::ModelSpec& spec) {
  ParameterFit fit;
  std::vector<WeightedLogData> data;
  for (const FitRun& r : runs) {
    data.push_back(log_data(*r.dem, "inertial_number", r.options, 0));
    fit.points += int(data.back().y.size());
  }
  if (fit.points < 3) {
    fit.status = "fewer than 3 strips with I > 0";
    return fit;
  }
  auto chi2 = [&](double log_a) {
    ModelParams p = params;
    continuum::model_parameter(p, spec.fitted) = std::exp(log_a);
    double c = 0;
    for (std::size_t run = 0; run < runs.size(); ++run) {
      const WeightedLogData& d = data[run];
      if (d.y.empty()) continue;
      const continuum::RunStress& rs = *runs[run].stress;
      const ModelPrediction m = continuum::predict_on_stress(spec.name, rs.grid, rs.stress, p, "dem-stress");
      for (std::size_t k = 0; k < d.y.size(); ++k) {
        const double r = (log_or_floor(model_at(m.y, m.inertial_number, d.y[k])) - d.log_dem[k]) / d.sigma[k];
        c += r * r;
      }
    }
    return c;
  };
  const double lo = std::log(spec.fit_lo), hi = std::log(spec.fit_hi);
  const int scan = 25;
  double best = lo, best_c = std::numeric_limits<double>::infinity();
  for (int i = 0; i < scan; ++i) {
    const double u = lo + (hi - lo) * i / (scan - 1);
    const double c = chi2(u);
    if (c < best_c) best_c = c, best = u;
  }
  const double step = (hi - lo) / (scan - 1);
  double a = best - step, b = best + step;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = chi2(x1), f2 = chi2(x2);
  for (int it = 0; it < 60 && b - a > 1e-6; ++it) {
    if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = chi2(x1);
    else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = chi2(x2);
  }
  const double u = 0.5 * (a + b), c0 = chi2(u);
  const double h = 0.02;
  const double curvature = (chi2(u + h) - 2 * c0 + chi2(u - h)) / (h * h);  // d2 chi2 / d(log A)^2
  const int dof = std::max(1, fit.points - 1);
  fit.value = std::exp(u);
  fit.chi2_per_dof = c0 / dof;
  const double err_log = curvature > 0 ? std::sqrt(2.0 / curvature) * std::sqrt(std::max(1.0, fit.chi2_per_dof)) : NAN;
  fit.err = fit.value * err_log;
  fit.ok = std::isfinite(fit.err) && u > lo + 1e-9 && u < hi - 1e-9;
  fit.status = fit.ok ? "ok"
                      : std::string(spec.fitted) + " at the edge of [" + std::to_string(spec.fit_lo) + ", " +
                            std::to_string(spec.fit_hi) + "] or chi^2 flat";
  return fit;
}

namespace {
// The functor interface of Eigen's NonLinearOptimization module: residuals of log A_s, log B_s.
struct ScalingFunctor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  struct Run {
    WeightedLogData d;
    const std::vector<double>* y_all;
    const std::vector<double>* mu_all;
    double mu_0;
  };
  std::vector<Run> runs;
  int n = 0;
  int inputs() const { return 2; }
  int values() const { return n; }
  int operator()(const InputType& x, ValueType& f) const {
    Eigen::Index i = 0;
    for (const Run& run : runs) {
      if (run.d.y.empty()) continue;
      continuum::ScalingParams p{run.mu_0, std::exp(x[0]), std::exp(x[1]), continuum::LocalLaw{run.mu_0}};
      const auto r = continuum::scaling_inertial_number(*run.y_all, *run.mu_all, p);
      for (std::size_t k = 0; k < run.d.y.size(); ++k)
        f[i++] = (log_or_floor(r.inertial_number[run.d.strip[k]]) - run.d.log_dem[k]) / run.d.sigma[k];
    }
    return 0;
  }
};
}  // namespace

ScalingFit fit_scaling(const ProfileTable& dem, const ModelParams& params, const ScoreOptions& o) {
  return fit_scaling_pooled({{&dem, nullptr, o}}, params);
}

ScalingFit fit_scaling_pooled(const std::vector<FitRun>& runs, const ModelParams& params) {
  ScalingFit out;
  ScalingFunctor f;
  for (const FitRun& r : runs) {
    f.runs.push_back({log_data(*r.dem, "inertial_number", r.options, -1), &r.dem->y, &r.dem->columns.at("mu").value,
                      r.options.mu_s});
    f.n += int(f.runs.back().d.y.size());
  }
  const int n = f.n;
  out.A_s.points = out.B_s.points = n;
  if (n < 3) {
    out.A_s.status = out.B_s.status = "fewer than 3 sub-yield strips with I > 0";
    return out;
  }
  Eigen::NumericalDiff<ScalingFunctor> numeric(f);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<ScalingFunctor>> lm(numeric);
  Eigen::VectorXd x(2);
  x << std::log(params.scaling_A), std::log(std::max(params.scaling_B, 1e-6));
  const auto status = lm.minimize(x);
  Eigen::VectorXd r(n);
  f(x, r);
  const double chi2 = r.squaredNorm();
  const int dof = std::max(1, n - 2);
  Eigen::MatrixXd J(n, 2);
  numeric.df(x, J);
  const Eigen::Matrix2d jtj = J.transpose() * J;
  const Eigen::Matrix2d cov = jtj.inverse() * std::max(1.0, chi2 / dof);
  const bool ok = status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters && std::isfinite(chi2);
  out.A_s = {std::exp(x[0]), std::exp(x[0]) * std::sqrt(cov(0, 0)), chi2 / dof, n, ok, ok ? "ok" : "LM failed"};
  out.B_s = {std::exp(x[1]), std::exp(x[1]) * std::sqrt(cov(1, 1)), chi2 / dof, n, ok, ok ? "ok" : "LM failed"};
  return out;
}

}  // namespace nlgran::compare

#include "compare/score.h"

#include "continuum/interpolate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace nlgran::compare {

std::vector<std::size_t> scored_strips(const ProfileTable& dem, const ScoreOptions& o) {
  std::vector<std::size_t> out;
  if (dem.y.empty()) return out;
  const double w = dem.y.size() > 1 ? dem.y[1] - dem.y[0] : 1.0;
  const double top = dem.y.back() + 0.5 * w;
  for (std::size_t k = 0; k < dem.y.size(); ++k)
    if (!o.walled || (dem.y[k] > o.wall_margin && dem.y[k] < top - o.wall_margin)) out.push_back(k);
  return out;
}

double model_at(const std::vector<double>& y, const std::vector<double>& v, double at) {
  return continuum::interpolate_linear(y, v, at);
}

LogRms log_rms(const ProfileTable& dem, const std::string& name, const std::vector<double>& model,
               const ScoreOptions& o) {
  if (!dem.columns.count(name)) throw std::invalid_argument("missing dataset /profiles/" + name);
  if (!dem.columns.count("mu")) throw std::invalid_argument("missing dataset /profiles/mu");
  const auto& c = dem.columns.at(name);
  const auto& mu = dem.columns.at("mu").value;
  double sum[3] = {0, 0, 0}, wsum[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  int zeros = 0;
  const auto strips = scored_strips(dem, o);
  for (std::size_t idx = 0; idx < strips.size(); ++idx) {
    const std::size_t k = strips[idx];
    const double v = c.value[k];
    if (!(v > 0) || !std::isfinite(v)) continue;
    double m = model[idx];
    if (!(m > 0) || !std::isfinite(m)) m = 1e-10, ++zeros;
    const double rel = std::max(c.err.size() > k && std::isfinite(c.err[k]) ? c.err[k] / v : 0.0, 0.01);
    const double sigma = rel / std::log(10.0);
    const double w = 1 / (sigma * sigma), r = std::log10(m / v);
    const int side = mu[k] > o.mu_s ? 2 : 1;
    for (int s : {0, side}) sum[s] += w * r * r, wsum[s] += w, ++count[s];
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto rms = [&](int s) { return wsum[s] > 0 ? std::sqrt(sum[s] / wsum[s]) : nan; };
  return {rms(0), rms(1), rms(2), count[0], count[1], count[2], zeros};
}

ModelScore score_model(const ProfileTable& dem, const ModelPrediction& m, const ScoreOptions& o) {
  ModelScore s;
  s.model = m.model;
  s.mode = m.mode;
  s.status = m.status;
  s.runtime_seconds = m.runtime_seconds;
  const auto strips = scored_strips(dem, o);
  std::vector<double> I, D;
  for (std::size_t k : strips) {
    I.push_back(model_at(m.y, m.inertial_number, dem.y[k]));
    D.push_back(model_at(m.y, m.diffusivity, dem.y[k]));
  }
  s.I = log_rms(dem, "inertial_number", I, o);
  s.D = log_rms(dem, "diffusivity", D, o);
  return s;
}

bool flowing_steady_state(const ModelScore& s) {
  const bool arrested = s.I.strips > 0 && s.I.zero_strips == s.I.strips;
  return s.status.rfind("ok", 0) == 0 && !arrested;
}

}  // namespace nlgran::compare

#include "continuum/stress_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nlgran::continuum {

StressProfile StressProfile::on(const Grid& grid) const {
  const std::size_t n = y.size();
  StressProfile out;
  out.y = grid.y();
  out.mu.resize(out.y.size());
  out.pressure.resize(out.y.size());
  out.shear_sign.resize(out.y.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < out.y.size(); ++i) {
    const double yi = out.y[i];
    while (k + 2 < n && y[k + 1] < yi) ++k;
    double w = (yi - y[k]) / (y[k + 1] - y[k]);
    w = std::clamp(w, 0.0, 1.0);
    out.mu[i] = (1 - w) * mu[k] + w * mu[k + 1];
    out.pressure[i] = (1 - w) * pressure[k] + w * pressure[k + 1];
    out.shear_sign[i] = w < 0.5 ? shear_sign[k] : shear_sign[k + 1];
  }
  return out;
}

StressProfile stress_from_strips(const std::vector<double>& y, const std::vector<double>& sigma_xy,
                                 const std::vector<double>& sigma_yy) {
  if (y.size() != sigma_xy.size() || y.size() != sigma_yy.size())
    throw std::invalid_argument("y, sigma_xy and sigma_yy have different lengths");
  StressProfile s;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!(sigma_yy[i] > 0) || !std::isfinite(sigma_xy[i]) || !std::isfinite(y[i])) continue;
    s.y.push_back(y[i]);
    s.pressure.push_back(sigma_yy[i]);
    s.mu.push_back(std::fabs(sigma_xy[i]) / sigma_yy[i]);
    s.shear_sign.push_back(velocity_gradient_sign(sigma_xy[i]));
  }
  if (s.y.size() < 2) throw std::invalid_argument("fewer than two strips with sigma_yy > 0");
  for (std::size_t i = 0; i + 1 < s.y.size(); ++i)
    if (!(s.y[i + 1] > s.y[i])) throw std::invalid_argument("strip positions are not increasing");
  return s;
}

namespace {
StressProfile from_stress(const Grid& grid, const std::vector<double>& sxy, const std::vector<double>& syy) {
  StressProfile s;
  s.y = grid.y();
  s.mu.resize(s.y.size());
  s.pressure = syy;
  s.shear_sign.resize(s.y.size());
  for (std::size_t i = 0; i < s.y.size(); ++i) {
    s.mu[i] = std::fabs(sxy[i]) / syy[i];
    s.shear_sign[i] = velocity_gradient_sign(sxy[i]);
  }
  return s;
}
}  // namespace

StressProfile plane_shear_statics(const Grid& grid, double mu) {
  const std::vector<double> sxy(grid.nodes(), -mu), syy(grid.nodes(), 1.0);
  return from_stress(grid, sxy, syy);
}

StressProfile poiseuille_statics(const Grid& grid, double phi, double gravity) {
  const double h = grid.top();
  std::vector<double> sxy(grid.nodes()), syy(grid.nodes(), 1.0);
  for (std::size_t i = 0; i < grid.nodes(); ++i) sxy[i] = phi * gravity * (grid.y()[i] - 0.5 * h);
  return from_stress(grid, sxy, syy);
}

StressProfile plane_shear_gravity_statics(const Grid& grid, double phi, double gravity, double tau) {
  const double h = grid.top();
  std::vector<double> sxy(grid.nodes(), -tau), syy(grid.nodes());
  for (std::size_t i = 0; i < grid.nodes(); ++i) syy[i] = 1.0 + phi * gravity * (h - grid.y()[i]);
  return from_stress(grid, sxy, syy);
}

}  // namespace nlgran::continuum

#include "dem/local_law_fit.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nlgran::dem {

LocalLawFit fit_local_law(const std::vector<LocalLawPoint>& p) {
  if (p.size() < 2) throw std::invalid_argument("the local-law fit needs at least two runs");
  double i_min = p[0].inertial_number, i_max = i_min;
  for (const auto& q : p) i_min = std::min(i_min, q.inertial_number), i_max = std::max(i_max, q.inertial_number);
  if (!(i_max > i_min)) throw std::invalid_argument("the local-law fit needs two different inertial numbers");

  LocalLawFit fit;
  fit.points = int(p.size());
  double b = 1.0;
  for (int iter = 0; iter < 20; ++iter) {
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& q : p) {
      double var = q.mu_err * q.mu_err + b * b * q.inertial_number_err * q.inertial_number_err;
      if (!(var > 0)) var = 1e-12;
      const double w = 1.0 / var;
      sw += w, sx += w * q.inertial_number, sy += w * q.mu;
      sxx += w * q.inertial_number * q.inertial_number, sxy += w * q.inertial_number * q.mu;
    }
    const double det = sw * sxx - sx * sx;
    const double b_new = (sw * sxy - sx * sy) / det;
    fit.mu_s = (sxx * sy - sx * sxy) / det;
    fit.b = b_new;
    fit.mu_s_err = std::sqrt(sxx / det);
    fit.b_err = std::sqrt(sw / det);
    const bool converged = std::fabs(b_new - b) < 1e-10 * (1 + std::fabs(b));
    b = b_new;
    if (converged) break;
  }
  double chi2 = 0;
  for (const auto& q : p) {
    double var = q.mu_err * q.mu_err + b * b * q.inertial_number_err * q.inertial_number_err;
    if (!(var > 0)) var = 1e-12;
    const double r = q.mu - fit.mu_s - fit.b * q.inertial_number;
    chi2 += r * r / var;
  }
  const int dof = int(p.size()) - 2;
  fit.chi2_per_dof = dof > 0 ? chi2 / dof : 0;
  if (dof > 0 && fit.chi2_per_dof > 1) {
    const double s = std::sqrt(fit.chi2_per_dof);
    fit.mu_s_err *= s;
    fit.b_err *= s;
  }
  return fit;
}

namespace {
double jop_mu(double mu_s, double span, double I_0, double I) { return mu_s + span * I / (I + I_0); }

// Residuals (mu_k - law(I_k)) / s_k over x = (mu_s, ln span, ln I_0), s_k^2 = err_mu^2 + slope^2 err_I^2.
struct JopFunctor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  const std::vector<LocalLawPoint>& p;
  explicit JopFunctor(const std::vector<LocalLawPoint>& points) : p(points) {}
  int inputs() const { return 3; }
  int values() const { return int(p.size()); }
  int operator()(const InputType& x, ValueType& f) const {
    const double span = std::exp(x[1]), I_0 = std::exp(x[2]);
    for (std::size_t k = 0; k < p.size(); ++k) {
      const double I = p[k].inertial_number;
      const double slope = span * I_0 / ((I + I_0) * (I + I_0));
      double var = p[k].mu_err * p[k].mu_err + slope * slope * p[k].inertial_number_err * p[k].inertial_number_err;
      if (!(var > 0)) var = 1e-12;
      f[Eigen::Index(k)] = (p[k].mu - jop_mu(x[0], span, I_0, I)) / std::sqrt(var);
    }
    return 0;
  }
};
}  // namespace

JopLawFit fit_jop_law(const std::vector<LocalLawPoint>& p) {
  JopLawFit fit;
  fit.points = int(p.size());
  std::vector<double> distinct;
  for (const auto& q : p)
    if (std::find(distinct.begin(), distinct.end(), q.inertial_number) == distinct.end()) distinct.push_back(q.inertial_number);
  if (distinct.size() < 3) return fit;
  // start from the linear fit: the slope at yield span / I_0 = b, with the saturation well above
  const LocalLawFit linear = fit_local_law(p);
  const double span0 = std::max(0.1, 2 * (std::max_element(p.begin(), p.end(), [](auto& a, auto& b) {
                                            return a.mu < b.mu;
                                          })->mu - linear.mu_s));
  Eigen::VectorXd x(3);
  x << linear.mu_s, std::log(span0), std::log(span0 / std::max(linear.b, 1e-3));
  JopFunctor f(p);
  Eigen::NumericalDiff<JopFunctor> numeric(f);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<JopFunctor>> lm(numeric);
  const auto status = lm.minimize(x);
  Eigen::VectorXd r(Eigen::Index(p.size()));
  f(x, r);
  const double chi2 = r.squaredNorm();
  const int dof = int(p.size()) - 3;
  Eigen::MatrixXd J(Eigen::Index(p.size()), 3);
  numeric.df(x, J);
  const Eigen::Matrix3d jtj = J.transpose() * J;
  Eigen::Matrix3d cov = jtj.inverse();
  if (dof > 0 && chi2 / dof > 1) cov *= chi2 / dof;
  const double span = std::exp(x[1]), I_0 = std::exp(x[2]);
  fit.mu_s = x[0];
  fit.mu_2 = x[0] + span;
  fit.I_0 = I_0;
  fit.mu_s_err = std::sqrt(cov(0, 0));
  fit.mu_2_err = std::sqrt(std::max(0.0, cov(0, 0) + span * span * cov(1, 1) + 2 * span * cov(0, 1)));
  fit.I_0_err = I_0 * std::sqrt(cov(2, 2));
  fit.chi2_per_dof = dof > 0 ? chi2 / dof : 0;
  fit.ok = status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters && std::isfinite(chi2) &&
           cov.allFinite();
  return fit;
}

}  // namespace nlgran::dem

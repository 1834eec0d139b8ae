// Steady non-local fluidity against closed-form solutions (cosh, Airy, g = g_loc), its order of
// convergence on uniform and non-uniform grids, and the stiff and extreme cases the continuum
// models must survive.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "continuum/fluidity_steady.h"
#include "continuum/m_matrix_tridiagonal.h"

using namespace nlgran::continuum;

namespace {
const double kMuS = 0.26, kB = 1.1;

StressProfile uniform_stress(const Grid& g, double mu, double p = 1.0) {
  StressProfile s;
  s.y = g.y();
  s.mu.assign(g.nodes(), mu);
  s.pressure.assign(g.nodes(), p);
  s.shear_sign.assign(g.nodes(), 1.0);
  return s;
}

template <class Profile>
StressProfile stress_of(const Grid& g, Profile mu_of_y, double p = 1.0) {
  StressProfile s = uniform_stress(g, 0.0, p);
  for (std::size_t i = 0; i < g.nodes(); ++i) s.mu[i] = mu_of_y(g.y()[i]);
  return s;
}

FluidityParams params(double A) { return {{kMuS, kB}, A, 1.0}; }

template <class Exact>
double max_relative_error(const Grid& g, const std::vector<double>& f, Exact exact) {
  double err = 0, scale = 0;
  for (std::size_t i = 0; i < g.nodes(); ++i) {
    err = std::max(err, std::fabs(f[i] - exact(g.y()[i])));
    scale = std::max(scale, std::fabs(exact(g.y()[i])));
  }
  return err / scale;
}

// Airy Ai(x) for x >= 0 from the modified Bessel function K_{1/3}.
double airy_ai(double x) {
  const double pi = std::acos(-1.0);
  if (x == 0) return 1.0 / (std::pow(3.0, 2.0 / 3.0) * std::tgamma(2.0 / 3.0));
  return std::sqrt(x / 3.0) / pi * std::cyl_bessel_k(1.0 / 3.0, 2.0 / 3.0 * std::pow(x, 1.5));
}
}  // namespace

TEST_CASE("uniform mu below yield gives the cosh profile to second order", "[continuum][ngf]") {
  // A^2 g'' = (mu_s - mu) g, g(0) = 1, g'(H) = 0  =>  g = cosh((H - y)/xi) / cosh(H/xi).
  const double mu = 0.20, A = 0.8, H = 10.0;
  const double xi = A / std::sqrt(kMuS - mu);
  auto exact = [&](double y) { return std::cosh((H - y) / xi) / std::cosh(H / xi); };
  for (double ratio : {1.0, 0.3}) {  // uniform and clustered grids
    std::vector<double> errors;
    for (int n : {50, 100, 200, 400}) {
      const Grid g = Grid::clustered(0, H, n, ratio);
      const auto r = solve_steady_fluidity(g, uniform_stress(g, mu), params(A),
                                           {WallCondition::fixed(1.0), WallCondition::neumann()});
      errors.push_back(max_relative_error(g, r.fluidity, exact));
    }
    INFO("grid ratio " << ratio << " errors " << errors[0] << " " << errors[1] << " " << errors[2] << " "
                       << errors[3]);
    for (std::size_t k = 1; k < errors.size(); ++k) CHECK(std::log2(errors[k - 1] / errors[k]) > 1.9);
    CHECK(errors.back() < 2e-5);
  }
}

TEST_CASE("a linear sub-yield stress gives the Airy plug profile to second order", "[continuum][ngf]") {
  // Poiseuille plug: mu_s - mu = s u grows linearly with the distance u from the yield point, so
  // A^2 g'' = s u g and g = Ai((s/A^2)^(1/3) u). Fixed values from Ai at both ends.
  const double s = 0.036, A = 0.8, U = 12.0;
  const double k = std::cbrt(s / (A * A));
  auto exact = [&](double u) { return airy_ai(k * u); };
  std::vector<double> errors;
  for (int n : {40, 80, 160, 320}) {
    const Grid g = Grid::uniform(0, U, n);
    const auto stress = stress_of(g, [&](double u) { return kMuS - s * u; });
    const auto r = solve_steady_fluidity(g, stress, params(A),
                                         {WallCondition::fixed(exact(0)), WallCondition::fixed(exact(U))});
    errors.push_back(max_relative_error(g, r.fluidity, exact));
  }
  INFO("errors " << errors[0] << " " << errors[1] << " " << errors[2] << " " << errors[3]);
  for (std::size_t j = 1; j < errors.size(); ++j) CHECK(std::log2(errors[j - 1] / errors[j]) > 1.9);
  CHECK(errors.back() < 1e-4);
}

TEST_CASE("mu above yield with Neumann walls gives g = g_loc", "[continuum][ngf]") {
  const Grid g = Grid::uniform(0, 20, 200);
  const double mu = 0.35, P = 2.5;
  const auto r = solve_steady_fluidity(g, uniform_stress(g, mu, P), params(0.8), {});
  const double g_loc = std::sqrt(P) * (mu - kMuS) / (kB * mu);
  for (double v : r.fluidity) REQUIRE(v == Approx(g_loc).epsilon(1e-12));
}

TEST_CASE("the fluidity is non-negative and finite on rough stress profiles", "[continuum][ngf]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mu_dist(0.0, 0.5), p_dist(0.1, 10.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Grid g = Grid::uniform(0, 30, 60);
    StressProfile s = uniform_stress(g, 0.0);
    for (std::size_t i = 0; i < g.nodes(); ++i) s.mu[i] = mu_dist(rng), s.pressure[i] = p_dist(rng);
    for (const char* bc : {"neumann", "local", "zero"}) {
      const WallCondition w = WallCondition::from_key(bc);
      const auto r = solve_steady_fluidity(g, s, params(trial % 2 ? 0.8 : 0.01), {w, w});
      for (double v : r.fluidity) REQUIRE((std::isfinite(v) && v >= 0));
    }
  }
}

TEST_CASE("A to zero tends to the local law", "[continuum][ngf][extreme]") {
  const Grid g = Grid::uniform(0, 30, 300);
  const auto stress = stress_of(g, [](double y) { return 0.2 + 0.004 * y; });  // yield at y = 15
  const LocalLaw law{kMuS, kB};
  double previous = 1e300;
  for (double A : {0.1, 0.01, 0.001, 0.0}) {
    const auto r = solve_steady_fluidity(g, stress, params(A), {});
    double diff = 0;  // away from the yield point and the walls
    for (std::size_t i = 0; i < g.nodes(); ++i) {
      const double y = g.y()[i];
      if (std::fabs(y - 15) < 2 || y < 1 || y > 29) continue;
      diff = std::max(diff, std::fabs(r.fluidity[i] - law.fluidity(stress.mu[i], 1.0)));
    }
    INFO("A = " << A << " max |g - g_loc| = " << diff);
    CHECK(diff <= previous);
    previous = diff;
    if (A == 0.0) CHECK(diff == 0.0);
    if (A == 0.001) CHECK(diff < 1e-6);
  }
}

TEST_CASE("cooperativity length much smaller than the grid spacing stays monotone", "[continuum][ngf][extreme]") {
  // xi = A / sqrt|mu - mu_s| ~ 1e-4 d on a grid of spacing 1 d: g must be g_loc to rounding away
  // from the yield point, non-negative and without overshoot everywhere.
  const Grid g = Grid::uniform(0, 40, 40);
  const auto stress = stress_of(g, [](double y) { return 0.2 + 0.0031 * y; });
  const auto r = solve_steady_fluidity(g, stress, params(1e-5), {});
  const LocalLaw law{kMuS, kB};
  double gmax = 0;
  for (std::size_t i = 0; i < g.nodes(); ++i) gmax = std::max(gmax, law.fluidity(stress.mu[i], 1.0));
  for (std::size_t i = 0; i < g.nodes(); ++i) {
    REQUIRE(r.fluidity[i] >= 0);
    REQUIRE(r.fluidity[i] <= gmax * (1 + 1e-12));
    if (std::fabs(stress.mu[i] - kMuS) > 0.01) CHECK(r.fluidity[i] == Approx(law.fluidity(stress.mu[i], 1.0)).margin(1e-9));
  }
}

TEST_CASE("cooperativity length much larger than the flow gives the averaged fluidity", "[continuum][ngf][extreme]") {
  // xi >> H with Neumann walls: g tends to a constant, the reaction-weighted mean of g_loc
  // (integrate A^2 g'' = |mu - mu_s| (g - g_loc) over the flow). A = 1e6 gives xi ~ 1e7 H.
  const Grid g = Grid::uniform(0, 20, 200);
  const auto stress = stress_of(g, [](double y) { return 0.2 + 0.006 * y; });
  const auto r = solve_steady_fluidity(g, stress, params(1e6), {});
  const LocalLaw law{kMuS, kB};
  double num = 0, den = 0;
  for (std::size_t i = 0; i < g.nodes(); ++i) {
    const double w = g.control_volume(i) * std::fabs(stress.mu[i] - kMuS);
    num += w * law.fluidity(stress.mu[i], 1.0);
    den += w;
  }
  for (double v : r.fluidity) REQUIRE(v == Approx(num / den).epsilon(1e-9));
}

TEST_CASE("mu equal to mu_s exactly at nodes is regular", "[continuum][ngf][extreme]") {
  const Grid g = Grid::uniform(0, 10, 10);
  // A profile through mu_s at the node y = 5, and one with mu = mu_s at every node.
  const auto crossing = stress_of(g, [](double y) { return kMuS + 0.01 * (y - 5); });
  const auto r = solve_steady_fluidity(g, crossing, params(0.8), {});
  for (double v : r.fluidity) REQUIRE((std::isfinite(v) && v >= 0));
  CHECK(r.fluidity[5] > 0);  // non-local flow reaches the yield point
  CHECK(r.status == "ok");
  const auto flat = solve_steady_fluidity(g, uniform_stress(g, kMuS), params(0.8), {});
  for (double v : flat.fluidity) REQUIRE(v == 0.0);
  CHECK(flat.status.rfind("degenerate", 0) == 0);
  // The same at yield but with one fixed wall value: then g is that value everywhere.
  const auto fixed = solve_steady_fluidity(g, uniform_stress(g, kMuS), params(0.8),
                                           {WallCondition::fixed(0.3), WallCondition::neumann()});
  for (double v : fixed.fluidity) REQUIRE(v == Approx(0.3).epsilon(1e-14));
}

TEST_CASE("the fluidity scales as sqrt(P) over twelve decades of pressure", "[continuum][ngf][extreme]") {
  // g_loc is proportional to sqrt(P) and the equation is linear in g: g(P) / sqrt(P) must not
  // depend on P (1e-6 ... 1e6) to rounding.
  const Grid g = Grid::uniform(0, 30, 300);
  const auto base = stress_of(g, [](double y) { return 0.2 + 0.004 * y; });
  const auto reference = solve_steady_fluidity(g, base, params(0.8), {}).fluidity;
  for (double P : {1e-6, 1e-3, 1e3, 1e6}) {
    StressProfile s = base;
    s.pressure.assign(g.nodes(), P);
    const auto r = solve_steady_fluidity(g, s, params(0.8), {});
    for (std::size_t i = 0; i < g.nodes(); ++i)
      REQUIRE(r.fluidity[i] / std::sqrt(P) == Approx(reference[i]).epsilon(1e-12).margin(1e-300));
  }
}

TEST_CASE("a flow of height 1e4 d is solved on a coarse and a fine grid", "[continuum][ngf][extreme]") {
  const double H = 1e4;
  for (int n : {400, 100000}) {
    const Grid g = Grid::uniform(0, H, n);
    const auto s = stress_of(g, [&](double y) { return 0.3 / (1 + 0.0019 * (H - y) / 1.0); });
    const auto r = solve_steady_fluidity(g, s, params(0.8), {});
    bool creeping = false;
    for (std::size_t i = 0; i < g.nodes(); ++i) {
      REQUIRE((std::isfinite(r.fluidity[i]) && r.fluidity[i] >= 0));
      creeping = creeping || (s.mu[i] < kMuS && r.fluidity[i] > 0);
    }
    CHECK(creeping);
  }
}

TEST_CASE("the tridiagonal M-matrix solve agrees with a dense LU solve", "[continuum][ngf]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 2 + std::size_t(trial) * 7;
    MMatrixTridiagonal sys;
    sys.conductance.resize(n - 1);
    sys.reaction.resize(n);
    sys.source.resize(n);
    for (auto& k : sys.conductance) k = std::pow(10.0, 4 * u(rng) - 2);
    for (auto& s : sys.reaction) s = u(rng) < 0.2 ? 0.0 : std::pow(10.0, 6 * u(rng) - 4);
    for (auto& r : sys.source) r = u(rng);
    if (trial % 2) sys.first_value = u(rng);
    if (trial % 3 == 0) sys.last_value = u(rng);
    if (!sys.first_value && !sys.last_value) sys.reaction[n / 2] = 1.0;  // regular: one reaction at least
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(n));
    Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(n));
    for (std::size_t i = 0; i < n; ++i) {
      const auto ii = Eigen::Index(i);
      a(ii, ii) = sys.reaction[i];
      b(ii) = sys.source[i];
      if (i > 0) a(ii, ii) += sys.conductance[i - 1], a(ii, ii - 1) = -sys.conductance[i - 1];
      if (i + 1 < n) a(ii, ii) += sys.conductance[i], a(ii, ii + 1) = -sys.conductance[i];
    }
    auto fix = [&](std::size_t i, double v) {
      a.row(Eigen::Index(i)).setZero();
      a(Eigen::Index(i), Eigen::Index(i)) = 1.0;
      b(Eigen::Index(i)) = v;
    };
    if (sys.first_value) fix(0, *sys.first_value);
    if (sys.last_value) fix(n - 1, *sys.last_value);
    const Eigen::VectorXd dense = a.fullPivLu().solve(b);
    std::vector<double> g;
    const TridiagonalSolveStatus st = solve_m_matrix_tridiagonal(sys, g);
    REQUIRE_FALSE(st.singular);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(g[i] == Approx(dense(Eigen::Index(i))).epsilon(1e-7).margin(1e-12));
  }
}

TEST_CASE("a subnormal pivot in the tridiagonal solve gives the quotient, not inf", "[continuum][ngf][extreme]") {
  // No links; reaction and source 1e-310 (below the smallest normal double): g = source / reaction = 1.
  // A reciprocal pivot (1 / 1e-310 = inf) would give inf here.
  MMatrixTridiagonal sys;
  sys.conductance.assign(3, 0.0);
  sys.reaction.assign(4, 1e-310);
  sys.source.assign(4, 1e-310);
  std::vector<double> g;
  solve_m_matrix_tridiagonal(sys, g);
  for (double v : g) REQUIRE(v == Approx(1.0).epsilon(1e-12));
}

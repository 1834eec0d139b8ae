// Dynamic non-local fluidity (CVODE march and KINSOL Newton): its steady states against the
// steady model and g_loc, and the growth or decay of a perturbation on an incline switching at
// H_stop = (pi/2) A d / sqrt(mu - mu_s), with the growth rate measured.
#include <catch2/catch.hpp>

#include <cmath>

#include "continuum/fluidity_dynamic.h"
#include "continuum/stress_profile.h"

using namespace nlgran::continuum;

namespace {
const double kMuS = 0.26, kB = 1.1;
FluidityParams params(double A, double t0 = 1.0) { return {{kMuS, kB}, A, t0}; }

template <class Profile>
StressProfile stress_of(const Grid& g, Profile mu_of_y, double p = 1.0) {
  StressProfile s;
  s.y = g.y();
  s.pressure.assign(g.nodes(), p);
  s.shear_sign.assign(g.nodes(), 1.0);
  for (double y : s.y) s.mu.push_back(mu_of_y(y));
  return s;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i])), scale = std::max(scale, std::fabs(b[i]));
  return d / scale;
}
}  // namespace

TEST_CASE("dynamic fluidity above yield relaxes to g_loc", "[continuum][ngf-dynamic]") {
  const Grid g = Grid::uniform(0, 20, 100);
  const auto s = stress_of(g, [](double) { return 0.4; }, 4.0);
  const double g_loc = 2.0 * (0.4 - kMuS) / (kB * 0.4);
  const auto newton = solve_dynamic_steady(g, s, params(0.8), {}, std::vector<double>(g.nodes(), 0.1));
  REQUIRE(newton.converged);
  const auto march = integrate_dynamic_fluidity(g, s, params(0.8), {}, std::vector<double>(g.nodes(), 0.1), {}, true);
  REQUIRE(march.converged);
  for (std::size_t i = 0; i < g.nodes(); ++i) {
    CHECK(newton.fluidity[i] == Approx(g_loc).epsilon(1e-9));
    CHECK(march.fluidity[i] == Approx(g_loc).epsilon(1e-5));
  }
}

TEST_CASE("below yield the dynamic steady state equals the steady model", "[continuum][ngf-dynamic]") {
  // Uniform sub-yield stress, creep fed by a small fixed fluidity at the bottom wall: the g^2
  // term is 1e-5 of the linear one, so both models must agree to that order.
  const Grid g = Grid::uniform(0, 15, 300);
  const double mu = 0.2;
  const double g_wall = 1e-5 * (kMuS - mu) / (kB * mu);
  const auto s = stress_of(g, [&](double) { return mu; });
  const WallConditions walls{WallCondition::fixed(g_wall), WallCondition::neumann()};
  const auto steady = solve_steady_fluidity(g, s, params(0.8), walls);
  const auto newton = solve_dynamic_steady(g, s, params(0.8), walls);
  std::vector<double> start(g.nodes(), g_wall);
  const auto march = integrate_dynamic_fluidity(g, s, params(0.8), walls, start, {}, true);
  REQUIRE(newton.converged);
  REQUIRE(march.converged);
  CHECK(max_relative_difference(newton.fluidity, steady.fluidity) < 1e-4);
  CHECK(max_relative_difference(march.fluidity, steady.fluidity) < 1e-4);
  CHECK(max_relative_difference(newton.fluidity, steady.fluidity) > 1e-8);  // the g^2 term is there
}

TEST_CASE("CVODE march and KINSOL Newton reach the same steady Poiseuille flow", "[continuum][ngf-dynamic]") {
  const Grid g = Grid::uniform(0, 40, 400);
  const auto s = poiseuille_statics(g, 0.8, 0.036);
  const LocalLaw law{kMuS, kB};
  std::vector<double> start(g.nodes());
  for (std::size_t i = 0; i < g.nodes(); ++i) start[i] = law.fluidity(s.mu[i], 1.0) + 1e-3;
  const auto march = integrate_dynamic_fluidity(g, s, params(0.8), {}, start, {}, true);
  const auto newton = solve_dynamic_steady(g, s, params(0.8), {});
  REQUIRE(march.converged);
  REQUIRE(newton.converged);
  INFO("march steps " << march.steps << " newton iterations " << newton.newton_iterations);
  CHECK(max_relative_difference(march.fluidity, newton.fluidity) < 1e-5);
  for (double v : newton.fluidity) REQUIRE(v >= 0);
  // Creep in the plug (mu < mu_s in |y - 20| < 0.26 / 0.0288 = 9.0)
  CHECK(newton.fluidity[200] > 0);
}

TEST_CASE("a perturbation on an incline grows above H_stop and decays below it", "[continuum][ngf-dynamic]") {
  // Linearised about g = 0: t0 dg/dt = A^2 g'' + (mu - mu_s) g with g(0) = 0, g'(H) = 0; the
  // slowest mode sin(pi y / 2H) grows at rate sigma = (mu - mu_s) - A^2 (pi / 2H)^2, which changes
  // sign at H_stop = (pi/2) A / sqrt(mu - mu_s).
  const double A = 0.8, mu = kMuS + 0.1, pi = std::acos(-1.0);
  const double h_stop = 0.5 * pi * A / std::sqrt(mu - kMuS);
  for (double factor : {0.9, 0.97, 1.03, 1.1}) {
    const double H = factor * h_stop;
    const Grid g = Grid::uniform(0, H, 200);
    const auto s = stress_of(g, [&](double) { return mu; });
    std::vector<double> start(g.nodes());
    for (std::size_t i = 0; i < g.nodes(); ++i) start[i] = 1e-9 * std::sin(0.5 * pi * g.y()[i] / H);
    DynamicOptions opt;
    opt.relative_tolerance = 1e-9;
    opt.output_times = {100.0, 200.0};
    FluidityTransient tr;
    const auto r = integrate_dynamic_fluidity(g, s, params(A), {WallCondition::zero(), WallCondition::neumann()},
                                              start, opt, false, &tr);
    REQUIRE(r.status == "ok");
    REQUIRE(tr.t.size() == 2);
    const std::size_t top = g.nodes() - 1;
    const double rate = std::log(tr.fluidity[g.nodes() + top] / tr.fluidity[top]) / (tr.t[1] - tr.t[0]);
    const double expected = (mu - kMuS) - A * A * std::pow(0.5 * pi / H, 2);
    INFO("H / H_stop = " << factor << " measured rate " << rate << " expected " << expected);
    CHECK((rate > 0) == (factor > 1));
    CHECK(rate == Approx(expected).epsilon(0.01));
  }
}

TEST_CASE("dynamic fluidity with nothing above yield decays to zero without failing", "[continuum][ngf-dynamic][extreme]") {
  const Grid g = Grid::uniform(0, 10, 50);
  const auto s = stress_of(g, [](double) { return 0.1; });
  const auto r = integrate_dynamic_fluidity(g, s, params(0.8), {}, std::vector<double>(g.nodes(), 1e-2), {}, true);
  for (double v : r.fluidity) REQUIRE((std::isfinite(v) && v >= 0 && v < 1e-2));
  const auto n = solve_dynamic_steady(g, s, params(0.8), {});
  for (double v : n.fluidity) REQUIRE(v == 0.0);
}

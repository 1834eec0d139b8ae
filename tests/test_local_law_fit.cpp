#include <catch2/catch.hpp>

#include <random>
#include <stdexcept>

#include "dem/local_law_fit.h"

using namespace nlgran::dem;

TEST_CASE("the local-law fit recovers mu_s and b from noisy points", "[fit]") {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0, 1);
  int inside = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::vector<LocalLawPoint> pts;
    for (double I : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2}) {
      const double err = 0.003;
      pts.push_back({I, 0.0, 0.26 + 1.1 * I + err * noise(rng), err});
    }
    const auto fit = fit_local_law(pts);
    inside += std::fabs(fit.mu_s - 0.26) < fit.mu_s_err;
    if (t == 0) {
      CHECK(fit.mu_s == Approx(0.26).margin(0.01));
      CHECK(fit.b == Approx(1.1).margin(0.1));
    }
  }
  // one-sigma intervals cover the truth about 68% of the time
  CHECK(inside > 0.55 * trials);
  CHECK(inside < 0.85 * trials);
}

TEST_CASE("the local-law fit refuses degenerate input", "[fit]") {
  CHECK_THROWS_AS(fit_local_law({{0.01, 0, 0.27, 0.01}}), std::invalid_argument);
  CHECK_THROWS_AS(fit_local_law({{0.01, 0, 0.27, 0.01}, {0.01, 0, 0.28, 0.01}}), std::invalid_argument);
}

TEST_CASE("the Jop-law fit recovers mu_s, mu_2 and I_0 and beats the linear law on concave data", "[fit]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, 1);
  const double mu_s = 0.26, mu_2 = 0.7, I_0 = 0.3, err = 0.002;
  int inside = 0;
  const int trials = 100;
  for (int t = 0; t < trials; ++t) {
    std::vector<LocalLawPoint> pts;
    for (double I : {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4})
      pts.push_back({I, 0.0, mu_s + (mu_2 - mu_s) * I / (I + I_0) + err * noise(rng), err});
    const auto jop = fit_jop_law(pts);
    REQUIRE(jop.ok);
    inside += std::fabs(jop.mu_s - mu_s) < jop.mu_s_err;
    if (t == 0) {
      CHECK(jop.mu_s == Approx(mu_s).margin(3 * jop.mu_s_err));
      CHECK(jop.mu_2 == Approx(mu_2).margin(3 * jop.mu_2_err));
      CHECK(jop.I_0 == Approx(I_0).margin(3 * jop.I_0_err));
      CHECK(jop.chi2_per_dof < 3);
      CHECK(fit_local_law(pts).chi2_per_dof > 10 * jop.chi2_per_dof);  // the linear law misses the curvature
    }
  }
  CHECK(inside > 0.5 * trials);
  CHECK(inside < 0.9 * trials);
  // two inertial numbers cannot fix three parameters
  CHECK_FALSE(fit_jop_law({{0.01, 0, 0.27, 0.01}, {0.02, 0, 0.28, 0.01}}).ok);
}

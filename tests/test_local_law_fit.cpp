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

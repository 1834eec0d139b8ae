// The scaling description: yield points of a profile, the far-field law I = A_s / (|dmu| |y-y0|^2),
// the finite limit at the yield point, and the local law above yield.
#include <catch2/catch.hpp>

#include <cmath>

#include "continuum/scaling_model.h"

using namespace nlgran::continuum;

TEST_CASE("yield points of a Poiseuille stress profile", "[continuum][scaling]") {
  // mu = 0.0288 |y - 20| crosses 0.26 at 20 -+ 9.0278
  std::vector<double> y, mu;
  for (int i = 0; i <= 400; ++i) y.push_back(0.1 * i), mu.push_back(0.0288 * std::fabs(0.1 * i - 20));
  const auto roots = yield_points(y, mu, 0.26);
  REQUIRE(roots.size() == 2);
  CHECK(roots[0] == Approx(20 - 0.26 / 0.0288).epsilon(1e-12));
  CHECK(roots[1] == Approx(20 + 0.26 / 0.0288).epsilon(1e-12));
}

TEST_CASE("the scaling law far below yield, at the yield point and above it", "[continuum][scaling]") {
  const ScalingParams p{0.26, 0.002, 0.03, LocalLaw{0.26, 1.1}};
  const double slope = 0.005;  // mu = 0.26 + slope (y - 10)
  std::vector<double> y, mu;
  for (int i = 0; i <= 2000; ++i) y.push_back(0.01 * i), mu.push_back(0.26 + slope * (0.01 * i - 10));
  const auto r = scaling_inertial_number(y, mu, p);
  REQUIRE(r.yield_points.size() == 1);
  for (std::size_t i = 0; i < y.size(); ++i) {
    REQUIRE((std::isfinite(r.inertial_number[i]) && r.inertial_number[i] >= 0));
    const double a = std::fabs(mu[i] - 0.26);
    if (mu[i] > 0.26) CHECK(r.inertial_number[i] == Approx(a / 1.1).epsilon(1e-12));
    if (y[i] < 1e-9) {  // x = a s = 0.5: the full F-
      CHECK(r.inertial_number[i] == Approx(a * 0.002 / (0.25 + 0.03 * std::sqrt(0.5))).epsilon(1e-12));
    }
  }
  // At the yield point the limit A_s sqrt(m) / B_s, and continuity next to it.
  CHECK(r.inertial_number[1000] == Approx(0.002 * std::sqrt(slope) / 0.03).epsilon(1e-9));
  CHECK(r.inertial_number[999] == Approx(r.inertial_number[1000]).epsilon(1e-3));
  // Far from the yield point, x >> 1: I -> A_s / (a s^2) (a steeper profile to reach x = 100).
  const auto far = scaling_inertial_number({0.0, 1.0, 500.0}, {0.06, 0.0604, 0.26}, p);  // x = 0.2 * 500
  CHECK(far.inertial_number[0] * 0.2 * 500 * 500 == Approx(0.002).epsilon(1e-4));
}

TEST_CASE("a sub-yield profile without a yield point has no scaling flow", "[continuum][scaling]") {
  const auto r = scaling_inertial_number({0, 1, 2}, {0.1, 0.1, 0.1}, ScalingParams{});
  for (double v : r.inertial_number) CHECK(v == 0.0);
  CHECK(r.status != "ok");
}

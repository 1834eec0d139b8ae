// The steadiness test on series of known drift.
#include <catch2/catch.hpp>

#include <random>

#include "dem/steadiness.h"

using namespace nlgran;
using namespace nlgran::dem;

namespace {
std::map<std::string, std::vector<double>> noisy_series(double drift, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.05);
  std::map<std::string, std::vector<double>> s;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.5 * k;
    s["t"].push_back(t);
    s["x"].push_back(1.0 + drift * t / 1000.0 + noise(rng));
  }
  return s;
}
}  // namespace

TEST_CASE("a series without drift is steady, one with a drift is not and its change is measured", "[steadiness]") {
  int flagged = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) flagged += !steady(series_trends(noisy_series(0.0, seed), {"x"}));
  CHECK(flagged <= 4);  // 4-sigma test with 8 degrees of freedom: 0.4% expected

  // a drift of 0.02 over the run: the block means' error is 0.05 / sqrt(200) ~ 0.0035
  const auto trends = series_trends(noisy_series(0.02, 7), {"x", "absent"});
  REQUIRE(trends.count("x") == 1);
  CHECK(trends.count("absent") == 0);
  const SeriesTrend& tr = trends.at("x");
  CHECK_FALSE(tr.steady);
  CHECK(tr.change == Approx(0.02 * 999.5 / 1000).margin(3 * tr.change_err));
  CHECK(tr.change_err < 0.005);
  std::vector<std::string> warnings;
  add_steadiness_warnings(trends, warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("not steady: x changed by") == 0);
}

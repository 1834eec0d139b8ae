// The shear-rate estimator of the strip profiles on synthetic grain motions whose mean velocity
// profile is known: a linear and a parabolic shear, a rigid plug that speeds up and slows down
// while its layers move in and out of the strips, and caged grains rattling fast about sites
// that creep slowly.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dem/strip_profiles.h"

using namespace nlgran::dem;
using nlgran::ProfileTable;

namespace {
constexpr double kLength = 20.0;

/// Grains on a square lattice of spacing 1 in [0, L) x [0, height): sites (x0, y0).
struct Lattice {
  Grains g;
  std::vector<double> x0, y0;
  Lattice(int columns, int rows, double y_offset) {
    g.resize(std::size_t(columns * rows));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        const std::size_t i = std::size_t(r * columns + c);
        g.set_diameter(i, 0.9);
        x0.push_back(c + 0.5), y0.push_back(r + y_offset);
      }
  }
};

double wrap(double x) { return x - kLength * std::floor(x / kLength); }

/// Sample `samples` states 0.1 apart; `place(t, i, x, y, vx)` sets grain i at time t.
template <class Place>
ProfileTable measure(Lattice& lat, const StripGrid& grid, int samples, Place place,
                     std::optional<double> jump = std::nullopt, int window = 1) {
  StripProfiles profiles(grid.count, 10, kLength);
  for (int s = 0; s < samples; ++s) {
    const double t = 0.1 * s;
    for (std::size_t i = 0; i < lat.g.size(); ++i) {
      double x = 0, y = 0, vx = 0;
      place(t, i, x, y, vx);
      lat.g.x[i] = wrap(x), lat.g.y[i] = y, lat.g.vx[i] = vx, lat.g.vy[i] = 0;
    }
    profiles.add_sample(s * 10 / samples, t, grid, lat.g, {});
  }
  return profiles.profiles(grid, jump, window);
}
}  // namespace

TEST_CASE("the transport shear rate of a linear and a parabolic shear is exact away from the ends") {
  // 20 strips of width 1 between walls; grains move with v(y) and stay on their rows
  Lattice lat(20, 20, 0.5);
  const StripGrid grid{0.0, 1.0, 20, false};
  SECTION("linear: every strip, ends included") {
    const auto table = measure(lat, grid, 200, [&](double t, std::size_t i, double& x, double& y, double& vx) {
      vx = 0.3 * lat.y0[i], x = lat.x0[i] + vx * t, y = lat.y0[i];
    });
    for (double gd : table.columns.at("shear_rate").value) CHECK(gd == Approx(0.3).epsilon(1e-9));
  }
  SECTION("parabolic: the symmetric windows have no curvature bias") {
    auto v = [](double y) { return 0.01 * (y - 10) * (y - 10); };
    const auto table = measure(lat, grid, 200, [&](double t, std::size_t i, double& x, double& y, double& vx) {
      vx = v(lat.y0[i]), x = lat.x0[i] + vx * t, y = lat.y0[i];
    });
    const auto& gd = table.columns.at("shear_rate").value;
    for (int k = 1; k < 19; ++k) CHECK(gd[std::size_t(k)] == Approx(0.02 * (k + 0.5 - 10)).margin(1e-9));
  }
}

TEST_CASE("the transport shear rate across the Lees-Edwards boundary adds the image velocity") {
  Lattice lat(20, 20, 0.5);
  const double rate = 0.05, height = 20;
  const StripGrid grid{0.0, 1.0, 20, true};
  const auto table = measure(lat, grid, 200, [&](double t, std::size_t i, double& x, double& y, double& vx) {
    vx = rate * (lat.y0[i] - 10), x = lat.x0[i] + vx * t, y = lat.y0[i];
  }, rate * height);
  for (double gd : table.columns.at("shear_rate").value) CHECK(gd == Approx(rate).epsilon(1e-9));
}

TEST_CASE("a rigid plug whose speed follows its height shows no shear, but the grain-weighted profile does") {
  // The plug's rows are 0.87 apart (a denser direction of the packing) and the plug moves up and
  // down by 0.3 as its speed goes up and down: rows enter and leave the strips in step with the
  // speed, so the grain-weighted mean velocity differs from strip to strip.
  Lattice lat(20, 20, 0.5);
  for (auto& y : lat.y0) y = 0.5 + (y - 0.5) * 0.87;
  const StripGrid grid{0.0, 1.0, 18, false};
  auto phase = [](double t) { return std::sin(2 * M_PI * t / 7.3); };
  const auto table = measure(lat, grid, 2000, [&](double t, std::size_t i, double& x, double& y, double& vx) {
    const double speed = 3.0 + 0.1 * phase(t);
    vx = speed, x = lat.x0[i] + 3.0 * t - 0.1 * 7.3 / (2 * M_PI) * std::cos(2 * M_PI * t / 7.3);
    y = lat.y0[i] + 0.3 * phase(t);
  });
  const auto& gd = table.columns.at("shear_rate").value;
  const auto& vx = table.columns.at("vx").value;
  double transport_max = 0, weighted_max = 0;
  for (int k = 1; k < 15; ++k) {  // windows within strips 0-16, which always hold a row
    INFO("strip " << k << " transport " << gd[std::size_t(k)]);
    transport_max = std::max(transport_max, std::fabs(gd[std::size_t(k)]));
    weighted_max = std::max(weighted_max, std::fabs(vx[std::size_t(k + 1)] - vx[std::size_t(k - 1)]) / 2);
  }
  CHECK(transport_max < 1e-9);
  CHECK(weighted_max > 1e-3);  // what the central difference of the grain-weighted profile gave
}

TEST_CASE("caged grains rattling fast about slowly creeping sites resolve the creep") {
  // Sites creep with v = 1e-4 y. Each grain rattles in its cage: at every sample it is somewhere
  // within 0.01 of its site with a velocity of rms 0.1 about the creep (the plug of PF H = 40),
  // both new at each sample (the rattling decorrelates within a sample interval). The sampled
  // velocities scatter by 0.1 / sqrt(grains x samples) = 3e-4 per block; the displacements only
  // by the cage size / block duration, ~4e-5 per strip and block.
  Lattice lat(20, 20, 0.5);
  const StripGrid grid{0.0, 1.0, 20, false};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cage(-0.01, 0.01);
  std::normal_distribution<double> rattle(0.0, 0.1);
  auto place = [&](double t, std::size_t i, double& x, double& y, double& vx) {
    vx = 1e-4 * lat.y0[i] + rattle(rng);
    x = lat.x0[i] + 1e-4 * lat.y0[i] * t + cage(rng);
    y = lat.y0[i];
  };
  // one strip on each side (the central difference) and two (the error a further 2x smaller)
  for (const auto& [window, limit] : {std::pair{1, 2e-5}, std::pair{2, 1e-5}}) {
    const auto table = measure(lat, grid, 5000, place, std::nullopt, window);
    const auto& gd = table.columns.at("shear_rate");
    const auto& vx = table.columns.at("vx");
    for (int k = 2; k < 18; ++k) {
      INFO("window " << window << ", strip " << k << ": " << gd.value[std::size_t(k)] << " +- "
                     << gd.err[std::size_t(k)] << ", sampled vx err " << vx.err[std::size_t(k)]);
      CHECK(gd.value[std::size_t(k)] == Approx(1e-4).margin(1.5 * limit));
      CHECK(gd.err[std::size_t(k)] < limit);
      // a central difference of the sampled velocities is 20x noisier and more
      CHECK(gd.err[std::size_t(k)] < vx.err[std::size_t(k)] / 20);
    }
  }
}

TEST_CASE("the packing fraction of a strip is the area of the disk pieces inside it") {
  // One sample of a lattice of disks (diameter 0.9, spacing 1) on strips of width 0.7, so that a
  // disk lies in two or three strips; each strip's phi against the area of the pieces summed
  // numerically (the chord length 2 sqrt(a^2 - (y - yc)^2) integrated by the midpoint rule).
  Lattice lat(20, 20, 0.37);
  const StripGrid grid{0.0, 0.7, 29, false};
  const auto table = measure(lat, grid, 1, [&](double, std::size_t i, double& x, double& y, double& vx) {
    x = lat.x0[i], y = lat.y0[i], vx = 0;
  });
  const auto& phi = table.columns.at("phi").value;
  REQUIRE(phi.size() == 29);
  const double a = 0.45;
  const int pieces = 20000;
  for (int k = 0; k < 29; ++k) {
    double area = 0;
    for (double yc : lat.y0) {
      const double lo = std::max(k * 0.7, yc - a), hi = std::min((k + 1) * 0.7, yc + a);
      if (hi <= lo) continue;
      const double h = (hi - lo) / pieces;
      for (int p = 0; p < pieces; ++p) {
        const double u = lo + (p + 0.5) * h - yc;
        area += 2 * std::sqrt(std::max(0.0, a * a - u * u)) * h;
      }
    }
    INFO("strip " << k);
    CHECK(phi[std::size_t(k)] == Approx(area / (kLength * 0.7)).epsilon(1e-6));
  }
  SECTION("across the periodic boundary: rows on the strip lines, every strip alike") {
    Lattice rows(20, 20, 0.0);  // row 0 lies half below y = 0: its lower halves count in strip 19
    const StripGrid ring{0.0, 1.0, 20, true};
    const auto t = measure(rows, ring, 1, [&](double, std::size_t i, double& x, double& y, double& vx) {
      x = rows.x0[i], y = rows.y0[i], vx = 0;
    });
    for (double p : t.columns.at("phi").value) CHECK(p == Approx(M_PI * a * a).epsilon(1e-12));
  }
}

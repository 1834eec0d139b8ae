// The contact law measured through the engine: restitution, Coulomb sliding, energy and momentum.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "engine_fixture.h"

using nlgran::GrainParams;
using nlgran::test::make_engine;

namespace {
/// Head-on collision of two unequal grains; returns the measured restitution.
double measured_restitution(double e, double dt_fraction) {
  GrainParams m;
  m.restitution = e;
  m.friction = 0.5;
  m.stiffness = 1000;
  const double d1 = 0.85, d2 = 1.15, v = 0.2;
  auto eng = make_engine({{10.0, 20.0, v, 0, 0, d1}, {10.0 + 0.5 * (d1 + d2) + 0.01, 20.0, -v, 0, 0, d2}}, m,
                         dt_fraction);
  const double before = eng.grains.vx[1] - eng.grains.vx[0];
  bool touched = false;
  for (int s = 0; s < 200000; ++s) {
    eng.step();
    if (eng.contacts > 0) touched = true;
    if (touched && eng.contacts == 0) break;
  }
  REQUIRE(touched);
  const double after = eng.grains.vx[1] - eng.grains.vx[0];
  return -after / before;
}
}  // namespace

TEST_CASE("a head-on collision of unequal grains returns the restitution", "[contact]") {
  for (double e : {0.5, 0.9}) {
    INFO("e = " << e);
    CHECK(measured_restitution(e, 0.02) == Approx(e).margin(1e-3));
  }
}

TEST_CASE("the clamped contact needs more damping than the textbook formula", "[contact]") {
  // With eta from -ln e / sqrt(pi^2 + ln^2 e) (no clamp) the measured e would be 0.550 at e = 0.5.
  const double zeta_textbook = -std::log(0.5) / std::sqrt(M_PI * M_PI + std::log(0.5) * std::log(0.5));
  CHECK(nlgran::dem::clamped_restitution(zeta_textbook) == Approx(0.550).margin(2e-3));
  CHECK(nlgran::dem::damping_ratio_for_restitution(0.5) > zeta_textbook);
}

namespace {
/// Impulse ratio |J_t| / J_n on grain 0 of an oblique impact, J summed along the instantaneous
/// contact normal and tangent, with the speed ratio tangential/normal = `obliquity`.
double impulse_ratio(double obliquity, double friction, double* spin) {
  GrainParams m;
  m.restitution = 0.7;
  m.friction = friction;
  m.stiffness = 1000;
  const double vn = 0.05;
  auto eng = make_engine({{10.0, 20.0, vn, obliquity * vn, 0, 1.1}, {11.005, 20.0, 0, 0, 0, 0.9}}, m, 0.02);
  double jn = 0, jt = 0;
  bool touched = false;
  for (int s = 0; s < 100000; ++s) {
    eng.step();
    if (eng.contacts > 0) {
      touched = true;
      double nx = eng.grains.x[0] - eng.grains.x[1], ny = eng.grains.y[0] - eng.grains.y[1];
      const double r = std::hypot(nx, ny);
      nx /= r, ny /= r;
      jn += (eng.grains.fx[0] * nx + eng.grains.fy[0] * ny) * eng.dt;
      jt += (-eng.grains.fx[0] * ny + eng.grains.fy[0] * nx) * eng.dt;
    }
    if (touched && eng.contacts == 0) break;
  }
  *spin = eng.grains.omega[0];
  return std::fabs(jt) / jn;
}
}  // namespace

TEST_CASE("an oblique sliding contact obeys the Coulomb cap", "[contact]") {
  double spin = 0;
  // grazing impact: slides throughout, the tangential impulse is mu_g times the normal one
  CHECK(impulse_ratio(5.0, 0.3, &spin) == Approx(0.3).margin(1e-3));
  CHECK(spin != 0.0);
  // nearly head-on: the spring sticks, the ratio stays below the cap
  CHECK(impulse_ratio(0.2, 0.3, &spin) < 0.9 * 0.3);
}

namespace {
/// Elastic frictionless gas: relative energy drift after a fixed time.
double energy_drift(double dt_fraction) {
  GrainParams m;
  m.restitution = 1.0;
  m.friction = 0.0;
  m.stiffness = 1000;
  auto eng = make_engine(nlgran::test::random_gas(7, 12, 0.6, 0.3, false), m, dt_fraction, 12);
  const double e0 = eng.kinetic_energy();
  const double t_end = 4.0;
  const int steps = int(std::lround(t_end / eng.dt));
  double worst = 0;
  for (int s = 0; s < steps; ++s) {
    eng.step();
    double pot = 0;  // elastic energy of the overlaps
    for (std::size_t i = 0; i < eng.grains.size(); ++i)
      for (auto k = eng.list.row_start[i]; k < eng.list.row_start[i + 1]; ++k) {
        const auto j = eng.list.partner[k];
        double dx = eng.grains.x[i] - eng.grains.x[j], dy = eng.grains.y[i] - eng.grains.y[j], dv = 0;
        eng.box.minimum_image(dx, dy, dv);
        const double ov = eng.grains.radius[i] + eng.grains.radius[j] - std::sqrt(dx * dx + dy * dy);
        if (ov > 0) pot += 0.5 * eng.law.normal_stiffness * ov * ov;
      }
    worst = std::max(worst, std::fabs(eng.kinetic_energy() + pot - e0) / e0);
  }
  return worst;
}
}  // namespace

TEST_CASE("energy is conserved at e = 1 and mu_g = 0 to second order in dt", "[contact][integrator]") {
  const double e1 = energy_drift(0.04), e2 = energy_drift(0.02), e3 = energy_drift(0.01);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  INFO("max relative energy error " << e1 << " " << e2 << " " << e3 << "; orders " << order1 << " " << order2);
  CHECK(e2 < 1e-3);
  CHECK(order1 > 1.8);
  CHECK(order2 > 1.8);
}

TEST_CASE("linear momentum is conserved by dissipative frictional contacts", "[contact]") {
  GrainParams m;  // paper material: e = 0.5, mu_g = 0.5
  auto eng = make_engine(nlgran::test::random_gas(3, 12, 0.75, 0.3, true), m, 0.02, 12, 2);
  auto momentum = [&] {
    double px = 0, py = 0;
    for (std::size_t i = 0; i < eng.grains.size(); ++i)
      px += eng.grains.mass[i] * eng.grains.vx[i], py += eng.grains.mass[i] * eng.grains.vy[i];
    return std::pair{px, py};
  };
  const auto [px0, py0] = momentum();
  const double e0 = eng.kinetic_energy();
  for (int s = 0; s < 5000; ++s) eng.step();
  const auto [px1, py1] = momentum();
  CHECK(std::fabs(px1 - px0) < 1e-10);
  CHECK(std::fabs(py1 - py0) < 1e-10);
  CHECK(eng.kinetic_energy() < 0.5 * e0);  // and the contacts did dissipate
}

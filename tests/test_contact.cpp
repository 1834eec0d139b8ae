// The contact laws measured through the engine: restitution (and, for Hertz, its independence
// of the impact velocity), the collision time behind dt, Coulomb sliding, energy and momentum.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <variant>

#include "engine_fixture.h"

using nlgran::GrainParams;
using nlgran::test::make_engine;

namespace {
const char* const kLaws[] = {"linear", "hertz"};

struct Collision {
  double restitution, duration;
};
/// Head-on collision of two grains of diameters d1, d2 approaching at 2v; returns the measured
/// restitution and the time the contact force lasted (with the clamp f_n >= 0 the force ends
/// before the overlap does).
Collision collide(const char* law, double e, double dt_fraction, double v = 0.2, double d1 = 0.85,
                  double d2 = 1.15) {
  GrainParams m;
  m.contact = law;
  m.restitution = e;
  m.friction = 0.5;
  m.stiffness = 1000;
  auto eng = make_engine({{10.0, 20.0, v, 0, 0, d1}, {10.0 + 0.5 * (d1 + d2) + 0.01, 20.0, -v, 0, 0, d2}}, m,
                         dt_fraction);
  const double before = eng.grains.vx[1] - eng.grains.vx[0];
  bool touched = false;
  int steps_in_contact = 0;
  for (int s = 0; s < 2000000; ++s) {
    eng.step();
    if (eng.contacts > 0) touched = true;
    if (eng.grains.fx[0] != 0) ++steps_in_contact;
    if (touched && eng.contacts == 0) break;
  }
  REQUIRE(touched);
  const double after = eng.grains.vx[1] - eng.grains.vx[0];
  return {-after / before, steps_in_contact * eng.dt};
}
}  // namespace

TEST_CASE("a head-on collision of unequal grains returns the restitution", "[contact]") {
  for (const char* law : kLaws)
    for (double e : {0.5, 0.9}) {
      INFO(law << " e = " << e);
      CHECK(collide(law, e, 0.02).restitution == Approx(e).margin(1e-3));
    }
}

TEST_CASE("the Hertz restitution is the same at every impact velocity, and the linear one too", "[contact][hertz]") {
  // the Tsuji dashpot keeps the collision self-similar: e at 2v = 0.02 and 2v = 2 within 1e-3
  for (const char* law : kLaws) {
    INFO(law);
    CHECK(collide(law, 0.5, 0.02, 0.01).restitution == Approx(0.5).margin(1e-3));
    CHECK(collide(law, 0.5, 0.02, 1.0).restitution == Approx(0.5).margin(1e-3));
  }
}

TEST_CASE("a Hertz contact lasts longer at a slower impact, as v^(-1/5), and a linear one does not", "[contact][hertz]") {
  const double slow = 0.005, fast = 0.5;  // half the approach speed
  const double hertz = collide("hertz", 0.5, 0.002, slow).duration / collide("hertz", 0.5, 0.002, fast).duration;
  const double linear = collide("linear", 0.5, 0.002, slow).duration / collide("linear", 0.5, 0.002, fast).duration;
  INFO("duration ratio slow/fast: hertz " << hertz << " linear " << linear);
  CHECK(hertz == Approx(std::pow(fast / slow, 0.2)).epsilon(0.01));
  CHECK(linear == Approx(1.0).epsilon(0.01));
}

TEST_CASE("the collision time behind dt is that of two mean grains at the impact velocity 1", "[contact]") {
  // elastic: the force lasts the collision time of either law; damped: the Hertz collision time
  // is the clamped force's duration (the linear one is pi / omega_d, longer than its clamped force)
  for (const char* law : kLaws)
    for (double e : {1.0, 0.5}) {
      if (e < 1 && std::string(law) == "linear") continue;
      GrainParams m;
      m.contact = law;
      m.restitution = e;
      m.stiffness = 1000;
      const double t_c = nlgran::dem::collision_time(nlgran::dem::contact_law(m));
      INFO(law << " e = " << e << ": collision_time " << t_c);
      // approach speed 1 = 2 v, both diameters 1
      CHECK(collide(law, e, 0.002, 0.5, 1.0, 1.0).duration == Approx(t_c).epsilon(0.005));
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
double impulse_ratio(const char* law, double obliquity, double friction, double* spin) {
  GrainParams m;
  m.contact = law;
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
  for (const char* law : kLaws) {
    INFO(law);
    double spin = 0;
    // grazing impact: slides throughout, the tangential impulse is mu_g times the normal one
    CHECK(impulse_ratio(law, 5.0, 0.3, &spin) == Approx(0.3).margin(1e-3));
    CHECK(spin != 0.0);
    // nearly head-on: the spring sticks, the ratio stays below the cap
    CHECK(impulse_ratio(law, 0.2, 0.3, &spin) < 0.9 * 0.3);
  }
}

namespace {
/// Elastic frictionless gas: relative energy drift after a fixed time.
double energy_drift(const char* law, double dt_fraction, std::uint64_t seed) {
  GrainParams m;
  m.contact = law;
  m.restitution = 1.0;
  m.friction = 0.0;
  m.stiffness = 1000;
  auto eng = make_engine(nlgran::test::random_gas(seed, 12, 0.6, 0.3, false), m, dt_fraction, 12);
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
        const double r_eff = eng.grains.radius[i] * eng.grains.radius[j] / (eng.grains.radius[i] + eng.grains.radius[j]);
        if (ov > 0) pot += std::visit([&](const auto& l) { return l.elastic_energy(ov, r_eff); }, eng.law);
      }
    worst = std::max(worst, std::fabs(eng.kinetic_energy() + pot - e0) / e0);
  }
  return worst;
}
}  // namespace

TEST_CASE("energy is conserved at e = 1 and mu_g = 0 to second order in dt", "[contact][integrator]") {
  // The largest energy error of one gas is averaged over 8 gases (seeds 5-12): for the linear law
  // one gas's order scatters from 0.84 to 3.05 between seeds (measured), as the force's derivative
  // jumps at contact and a collision's error depends on where in a step it begins; the Hertz
  // law's orders are 1.81-2.15. The mean over the gases is the second-order measurement.
  auto mean_drift = [](const char* law, double dt_fraction) {
    double sum = 0;
    for (std::uint64_t seed = 5; seed <= 12; ++seed) sum += energy_drift(law, dt_fraction, seed) / 8;
    return sum;
  };
  for (const char* law : kLaws) {
    const double e1 = mean_drift(law, 0.04), e2 = mean_drift(law, 0.02), e3 = mean_drift(law, 0.01);
    const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
    INFO(law << ": max relative energy error " << e1 << " " << e2 << " " << e3 << "; orders " << order1 << " "
             << order2);
    CHECK(e2 < 1e-3);
    CHECK(order1 > 1.8);
    CHECK(order2 > 1.8);
  }
}

TEST_CASE("linear momentum is conserved by dissipative frictional contacts", "[contact]") {
  for (const char* law : kLaws) {
  INFO(law);
  GrainParams m;  // paper material: e = 0.5, mu_g = 0.5
  m.contact = law;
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
}

TEST_CASE("the force pass's two loops give bit for bit the same run, and so does the timed choice",
          "[contact][force-loop]") {
  // A dense frictional gas in a sheared Lees-Edwards box: contacts open and close and carry
  // tangential history. By row (a branch per pair) and by block (no branch) must agree in every
  // bit; the timed choice runs both during its trials.
  using nlgran::dem::ForceKernel;
  for (const char* law : kLaws)
    for (int threads : {1, 2}) {
      INFO(law << ", " << threads << " threads");
      GrainParams m;
      m.contact = law;
      const auto gas = nlgran::test::random_gas(7, 24, 0.8, 0.3, true);
      auto by_row = make_engine(gas, m, 0.02, 24, threads);
      auto by_block = make_engine(gas, m, 0.02, 24, threads);
      auto timed = make_engine(gas, m, 0.02, 24, threads);
      by_row.force_kernel = ForceKernel::by_row;
      by_block.force_kernel = ForceKernel::by_block;
      for (auto* e : {&by_row, &by_block, &timed}) e->box = nlgran::dem::LeesEdwardsBox{24, 24, 0, 0.5};
      std::size_t fewest = SIZE_MAX, most = 0, with_history = 0;
      for (int s = 0; s < 3000; ++s) {
        for (auto* e : {&by_row, &by_block, &timed}) e->step();
        fewest = std::min(fewest, by_row.contacts), most = std::max(most, by_row.contacts);
        for (double xi : by_row.list.tangential_displacement) with_history += std::fabs(xi) > 0;
      }
      REQUIRE(by_row.rebuilds > 3);
      REQUIRE(fewest < most);  // contacts did open and close
      REQUIRE(with_history > 0);
      for (auto* e : {&by_block, &timed}) {
        const auto& a = by_row.grains;
        const auto& b = e->grains;
        CHECK(a.x == b.x);
        CHECK(a.y == b.y);
        CHECK(a.vx == b.vx);
        CHECK(a.vy == b.vy);
        CHECK(a.omega == b.omega);
        CHECK(a.fx == b.fx);
        CHECK(a.fy == b.fy);
        CHECK(a.torque == b.torque);
        CHECK(by_row.list.tangential_displacement == e->list.tangential_displacement);
        CHECK(by_row.contact_stress_xx == e->contact_stress_xx);
        CHECK(by_row.contact_stress_xy == e->contact_stress_xy);
        CHECK(by_row.contact_stress_yy == e->contact_stress_yy);
        CHECK(by_row.kinetic_yy == e->kinetic_yy);
      }
    }
}

TEST_CASE("the timed choice keeps by row once a pass by row is as fast as by block, else by block",
          "[contact][force-loop]") {
  // Pass times fed to KernelChoice as a force pass would after a list build: first by block (its
  // first pass slow, the caches cold after the build), then by row while the branch predictor
  // learns (its passes get faster).
  using nlgran::dem::ForceKernel;
  using nlgran::dem::KernelChoice;
  // feeds block times, then row times, until the choice is made; returns the passes by row run
  auto run = [](KernelChoice& c, std::vector<double> block, std::vector<double> row) {
    int rows = 0;
    std::size_t b = 0, r = 0;
    while (c.timing()) {
      const ForceKernel k = c.next();
      if (k == ForceKernel::by_block) {
        REQUIRE(b < block.size());
        c.done(k, block[b++]);
      } else {
        REQUIRE(r < row.size());
        c.done(k, row[r++]);
        ++rows;
      }
    }
    return rows;
  };
  KernelChoice c;
  // a small system: by row learns within a few passes and ends faster (us, as measured at 3.6k)
  CHECK(run(c, {300, 91, 89}, {160, 120, 100, 92, 88, 80}) == 5);
  CHECK(c.next() == ForceKernel::by_row);
  CHECK_FALSE(c.timing());
  // the next list build starts over; a large system: by row stays far slower, given up at pass 5
  c.restart();
  CHECK(c.timing());
  CHECK(c.next() == ForceKernel::by_block);
  CHECK(run(c, {5000, 1600, 1550}, {2900, 2850, 2800, 2820, 2830, 2810}) == KernelChoice::kGiveUpPass);
  CHECK(c.next() == ForceKernel::by_block);
  // by row close to by block but never as fast: given up after kRowPasses
  c.restart();
  CHECK(run(c, {100, 100, 100}, std::vector<double>(20, 110)) == KernelChoice::kRowPasses);
  CHECK(c.next() == ForceKernel::by_block);
  // an outlier block pass (an interrupt) does not count: the best of the trials does
  c.restart();
  CHECK(run(c, {100, 400, 100}, {150, 120, 101, 99}) == 4);
  CHECK(c.next() == ForceKernel::by_row);
}

TEST_CASE("on a team of threads every grain gets the forces one thread gives it", "[contact][threads]") {
  // Each thread sums its rows' forces on its own grains in the grains' arrays and on later
  // threads' grains in a buffer of its own, which the owner adds (Engine::reduce_part). A piece
  // of grains missed or added twice shows as a force far from one thread's; the sums' order
  // differs only in rounding. 16 threads on ~580 grains make slices about a cell row thick (~36
  // grains), so that the rows of one thread reach the grains of two later threads, and a grain
  // gets forces from two earlier threads' buffers (leaving the second out fails 5 checks here).
  auto gas = nlgran::test::random_gas(11, 24, 0.8, 0.3, true);
  for (auto& g : gas) g.diameter *= 1.03;  // pressed: touching from the first force pass
  GrainParams m;
  const nlgran::dem::LeesEdwardsBox sheared{24, 24, 0, 0.5};
  auto one = make_engine(gas, m, 0.02, 24, 1);
  one.box = sheared;
  REQUIRE(one.contacts > 100);
  // by grain id (the engines sort their grains alike only while their trajectories agree)
  auto by_id = [](const nlgran::dem::Grains& g, const auto& field) {
    std::vector<double> v(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) v[g.id[i]] = field[i];
    return v;
  };
  auto furthest = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
  };
  double f_scale = 0;
  for (double f : one.grains.fx) f_scale = std::max(f_scale, std::fabs(f));
  REQUIRE(f_scale > 0);
  const auto fx1 = by_id(one.grains, one.grains.fx), fy1 = by_id(one.grains, one.grains.fy),
             t1 = by_id(one.grains, one.grains.torque);
  const double syy1 = one.contact_stress_yy;
  for (int s = 0; s < 50; ++s) one.step();
  const auto x1 = by_id(one.grains, one.grains.x), vy1 = by_id(one.grains, one.grains.vy);
  for (int threads : {2, 3, 4, 16}) {
    INFO(threads << " threads");
    auto team = make_engine(gas, m, 0.02, 24, threads);
    team.box = sheared;
    CHECK(furthest(by_id(team.grains, team.grains.fx), fx1) < 1e-12 * f_scale);
    CHECK(furthest(by_id(team.grains, team.grains.fy), fy1) < 1e-12 * f_scale);
    CHECK(furthest(by_id(team.grains, team.grains.torque), t1) < 1e-12 * f_scale);
    CHECK(team.contact_stress_yy == Approx(syy1).epsilon(1e-12));
    for (int s = 0; s < 50; ++s) team.step();
    CHECK(furthest(by_id(team.grains, team.grains.x), x1) < 1e-9);
    CHECK(furthest(by_id(team.grains, team.grains.vy), vy1) < 1e-9);
  }
}

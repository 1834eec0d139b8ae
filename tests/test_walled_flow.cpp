// Walled flows measured: the weight of a packing at rest under gravity carried by sigma_yy, the
// uniform shear stress of PSG, the linear shear stress of PF, and the walls' rigid motion.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.h"
#include "dem/simulation.h"

using namespace nlgran;

namespace {
Scene walled(Geometry geometry, double height, double gravity, double wall_velocity, double duration) {
  Scene s;
  s.geometry = geometry;
  s.seed = 7;
  s.grains.stiffness = geometry == Geometry::poiseuille ? 1000 : 2500;
  s.box.height = height;
  s.box.length = 12;
  s.drive.gravity = gravity;
  s.drive.wall_velocity = wall_velocity;
  s.run.warmup = 20;
  s.run.duration = duration;
  s.measure.msd_origins = 10;
  return s;
}

// Weighted least-squares line through (y, v) with errors e over strips at least `margin` from
// either wall: slope, its error, and the mean phi there.
struct Line {
  double slope, slope_err, intercept;
};
Line fit_line(const ProfileTable& p, const std::string& name, double margin, double height) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  const auto& c = p.columns.at(name);
  for (std::size_t k = 0; k < p.y.size(); ++k) {
    if (p.y[k] < margin || p.y[k] > height - margin) continue;
    const double w = 1 / std::pow(std::max(c.err[k], 1e-6), 2);
    sw += w, sx += w * p.y[k], sy += w * c.value[k], sxx += w * p.y[k] * p.y[k], sxy += w * p.y[k] * c.value[k];
  }
  const double det = sw * sxx - sx * sx;
  return {(sw * sxy - sx * sy) / det, std::sqrt(sw / det), (sxx * sy - sx * sxy) / det};
}
double mean_in(const ProfileTable& p, const std::string& name, double margin, double height) {
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < p.y.size(); ++k)
    if (p.y[k] >= margin && p.y[k] <= height - margin) s += p.columns.at(name).value[k], ++n;
  return s / n;
}
}  // namespace

TEST_CASE("a packing at rest under gravity carries its weight in sigma_yy", "[dem][walls]") {
  // d sigma_yy / dy = -phi G (grain density 1): between two strips the drop of sigma_yy must be
  // the weight of the grains between them, G times the integral of phi, within 2%.
  const double G = 0.05;
  const auto sim = dem::make_simulation(walled(Geometry::plane_shear_gravity, 14, G, 0.0, 20), 1);
  const RunData d = sim->run();
  const auto& p = d.profiles;
  const auto& syy = p.columns.at("sigma_yy").value;
  const auto& phi = p.columns.at("phi").value;
  const std::size_t a = 3, b = p.y.size() - 4;  // 3 d from the walls
  double weight = 0;
  for (std::size_t k = a; k < b; ++k) weight += 0.5 * (phi[k] + phi[k + 1]) * G * (p.y[k + 1] - p.y[k]);
  INFO("sigma_yy " << syy[a] << " -> " << syy[b] << ", weight between " << weight);
  CHECK(syy[a] - syy[b] == Approx(weight).epsilon(0.02));
  CHECK(syy[b] == Approx(1.0 + G * mean_in(p, "phi", 0, p.y.back()) * (p.y.back() + 0.5 - p.y[b])).epsilon(0.05));
}

TEST_CASE("plane shear with gravity has a uniform shear stress", "[dem][walls]") {
  // 400 t_i: over 100 t_i the wall's mean stress ratio exceeded |tau| by 1.8% +- 1.1% (release
  // build) and 2.0% +- 2.0% (sanitizer build), standard deviations over seeds 1-10; seed 7 in the
  // sanitizer build reached 6.2%, beyond the 5% below (the 2% bias itself is not explained yet).
  // Over 400 t_i seed 7 gives 2.2% (release) and 1.1% (sanitizer).
  const double H = 14;
  const auto sim = dem::make_simulation(walled(Geometry::plane_shear_gravity, H, 0.019, 0.316, 400), 1);
  const RunData d = sim->run();
  const Line l = fit_line(d.profiles, "sigma_xy", 2.0, H);
  const double tau = mean_in(d.profiles, "sigma_xy", 2.0, H);
  INFO("sigma_xy slope " << l.slope << " +- " << l.slope_err << ", mean " << tau);
  CHECK(std::fabs(l.slope) < 3 * l.slope_err + 1e-4);
  CHECK(tau < 0);  // the top wall moves +x: dvx/dy > 0, compression-positive sigma_xy < 0
  // The top wall carries the same shear stress as the flow.
  const auto& ratio = d.series.at("top_wall_stress_ratio");
  double wall_mu = 0;
  for (double r : ratio) wall_mu += r / double(ratio.size());
  CHECK(wall_mu == Approx(std::fabs(tau) / 1.0).epsilon(0.05));
}

TEST_CASE("Poiseuille flow has a shear stress linear in y with slope phi G", "[dem][walls]") {
  const double H = 14, G = 0.08;  // mu at the walls ~ 0.45: above yield, the flow runs
  const auto sim = dem::make_simulation(walled(Geometry::poiseuille, H, G, 0.0, 100), 1);
  const RunData d = sim->run();
  const Line l = fit_line(d.profiles, "sigma_xy", 2.0, H);
  const double phi = mean_in(d.profiles, "phi", 2.0, H);
  INFO("sigma_xy slope " << l.slope << " +- " << l.slope_err << ", phi G = " << phi * G);
  CHECK(l.slope == Approx(phi * G).epsilon(0.05));
  // Walls fixed in x; the flow goes +x.
  CHECK(mean_in(d.profiles, "vx", 5.0, H) > 0);
}

TEST_CASE("cage escapes and trajectories are recorded when the scene asks", "[dem][walls]") {
  Scene s = walled(Geometry::plane_shear_gravity, 14, 0.05, 0.316, 40);
  s.measure.cage_events = true;
  s.measure.trajectory_every = 2.0;
  const auto sim = dem::make_simulation(s, 1);
  const RunData d = sim->run();
  // frames every 2 t_i over 40 t_i, each a complete configuration: every grain, walls included
  CHECK(d.trajectory_t.size() == Approx(20).margin(1));
  CHECK(d.trajectory_grains == d.stats.grains + d.stats.wall_grains);
  for (const auto* v : {&d.trajectory_x, &d.trajectory_y, &d.trajectory_vx, &d.trajectory_vy, &d.trajectory_omega})
    CHECK(v->size() == d.trajectory_t.size() * std::size_t(d.trajectory_grains));
  REQUIRE(d.trajectory_kind.size() == std::size_t(d.trajectory_grains));
  std::int64_t kinds[3] = {0, 0, 0};
  for (std::int8_t k : d.trajectory_kind) ++kinds[k];
  CHECK(kinds[0] == d.stats.grains);
  CHECK(kinds[1] > 0);
  CHECK(kinds[1] + kinds[2] == d.stats.wall_grains);
  // the top wall moves at v_w in every frame, the bottom wall stays; wall grains do not spin
  const std::size_t n = std::size_t(d.trajectory_grains), last = (d.trajectory_t.size() - 1) * n;
  for (std::size_t i = 0; i < n; ++i) {
    if (d.trajectory_kind[i] == 2) CHECK(d.trajectory_vx[last + i] == Approx(0.316));
    if (d.trajectory_kind[i] == 1) CHECK(d.trajectory_vx[last + i] == 0.0);
    if (d.trajectory_kind[i] != 0) CHECK(d.trajectory_omega[last + i] == 0.0);
    CHECK(d.trajectory_diameter[i] > 0.5);
  }
  // escapes happen, faster where the flow is faster (top half against bottom half)
  REQUIRE(!d.event_t.empty());
  const auto& nu = d.profiles.columns.at("cage_escape_rate").value;
  double bottom = 0, top = 0;
  for (std::size_t k = 1; k + 1 < nu.size(); ++k) (k < nu.size() / 2 ? bottom : top) += nu[k];
  INFO("escape rate bottom half " << bottom << " top half " << top);
  CHECK(top > bottom);
  for (std::size_t e = 1; e < d.event_t.size(); ++e) REQUIRE(d.event_t[e] >= d.event_t[e - 1]);
}

TEST_CASE("a guard stops a run that overlaps too much with one clear message", "[dem][walls]") {
  // E/P_w = 10: grains overlap by ~P_w d / E = 0.1 d under the wall pressure alone.
  Scene s = walled(Geometry::poiseuille, 14, 0.05, 0.0, 10);
  s.grains.stiffness = 10;
  const auto sim = dem::make_simulation(s, 1);
  try {
    sim->run();
    FAIL("the run did not stop");
  } catch (const SimulationError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.rfind("step ", 0) == 0);
    CHECK(m.find("overlap") != std::string::npos);
  }
}

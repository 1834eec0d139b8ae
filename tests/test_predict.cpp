// Predictions from the scene's statics: the PSG wall shear stress found from the wall velocity
// over 1e-9 ... 30 for every model, PF symmetry and the prediction file round trip.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <cstdio>

#include "continuum/predict.h"
#include "core/error.h"
#include "core/prediction_file.h"

using namespace nlgran;
using namespace nlgran::continuum;

namespace {
Scene walled_scene(Geometry geometry, double height, double gravity, double wall_velocity) {
  Scene s;
  s.geometry = geometry;
  s.name = "test";
  s.box.height = height;
  s.box.length = 40;
  s.drive.gravity = gravity;
  s.drive.wall_velocity = wall_velocity;
  return s;
}
}  // namespace

TEST_CASE("PSG wall shear stress reproduces the wall velocity from 1e-9 to 30", "[continuum][predict][extreme]") {
  for (const auto& name : all_model_names()) {
    double previous_tau = 0;
    for (double v_w : {1e-9, 1e-4, 0.316, 3.0, 30.0}) {
      const Scene scene = walled_scene(Geometry::plane_shear_gravity, 30, 0.019, v_w);
      const ModelPrediction m = predict_from_scene(model_from_name(name), scene, 300);
      INFO(name << " v_w = " << v_w << " status " << m.status);
      for (double g : m.shear_rate) REQUIRE((std::isfinite(g) && g >= 0));
      if (name == "scaling" && v_w < 0.01) {
        // The scaling description's sub-yield creep does not vanish as the top layer reaches
        // yield (0.026 here): slower walls have no solution, and say so.
        CHECK(!m.converged);
        CHECK(m.status.rfind("no solution", 0) == 0);
        continue;
      }
      const bool field_model = name == "ngf-dynamic" || name == "gradient";
      if (field_model && v_w < 1e-6) {
        // At v_w = 1e-9 the flow is a mode of amplitude eps ~ 1e-10 just past the bifurcation
        // from rest; its amplitude is fixed by a term of relative size b eps against the rounding
        // of the discrete Laplacian, so double precision resolves it to ~ eps_mach |L| / (b eps)
        // ~ 1e-4 (computed), not 1e-6: the prediction must be within that and say if it missed 1e-6.
        CHECK(std::fabs(m.stats.at("wall_velocity_residual")) < 1e-4);
        CHECK(m.converged == (std::fabs(m.stats.at("wall_velocity_residual")) <= 1e-6));
      } else {
        REQUIRE(m.converged);
        CHECK(m.vx.back() == Approx(v_w).epsilon(1e-6));
      }
      CHECK(m.vx.front() == 0.0);
      const double tau = m.parameters.at("wall_shear_stress");
      CHECK(tau > previous_tau);  // more wall velocity needs more shear stress
      CHECK(tau > scene.model.mu_s);
      previous_tau = tau;
    }
  }
}

TEST_CASE("PF statics give a symmetric flow with the plug creeping", "[continuum][predict]") {
  const Scene scene = walled_scene(Geometry::poiseuille, 40, 0.036, 0);
  for (const auto& name : all_model_names()) {
    const ModelPrediction m = predict_from_scene(model_from_name(name), scene, 400);
    INFO(name);
    REQUIRE(m.converged);
    for (std::size_t i = 0; i < m.y.size(); ++i)
      CHECK(m.shear_rate[i] == Approx(m.shear_rate[m.y.size() - 1 - i]).epsilon(1e-9).margin(1e-15));
    CHECK(std::fabs(m.vx.back()) < 1e-9 * (1 + *std::max_element(m.vx.begin(), m.vx.end())));
    const double mid_vx = m.vx[200];
    CHECK(mid_vx > 0);  // the body force pushes +x
    if (name != "local") CHECK(m.inertial_number[180] > 0);  // mu < mu_s there: creep
    if (name == "local") CHECK(m.inertial_number[180] == 0.0);
  }
}

TEST_CASE("A to zero makes ngf tend to the local law in PSG", "[continuum][predict][extreme]") {
  Scene scene = walled_scene(Geometry::plane_shear_gravity, 30, 0.019, 0.316);
  const double tau_local = predict_from_scene("local", scene, 600).parameters.at("wall_shear_stress");
  double previous = 1;
  for (double A : {0.5, 0.05, 0.005}) {
    scene.model.A = A;
    const double tau = predict_from_scene("ngf", scene, 600).parameters.at("wall_shear_stress");
    INFO("A = " << A << " tau " << tau << " local " << tau_local);
    CHECK(std::fabs(tau - tau_local) < previous);
    previous = std::fabs(tau - tau_local);
  }
  CHECK(previous < 2e-3);
}

TEST_CASE("a prediction file holds every model's profiles and statistics", "[continuum][predict][io]") {
  Scene scene = walled_scene(Geometry::poiseuille, 40, 0.036, 0);
  scene.source_text = "geometry = \"poiseuille\"\n";
  std::vector<ModelPrediction> models;
  for (const auto& name : all_model_names()) models.push_back(predict_from_scene(model_from_name(name), scene, 100));
  const std::string path = "test_prediction_roundtrip.h5";
  write_prediction_file(path, scene, "scene-stress", "", models, {});
  const PredictionFile f = read_prediction_file(path);
  REQUIRE(f.models.size() == all_model_names().size());
  for (const auto& m : f.models) {
    const auto& original = *std::find_if(models.begin(), models.end(), [&](const auto& o) { return o.model == m.model; });
    CHECK(m.inertial_number == original.inertial_number);
    CHECK(m.status == original.status);
    CHECK(m.mode == "scene-stress");
    CHECK(m.fluidity.empty() == (m.model == "local" || m.model == "scaling" || m.model == "gradient"));
  }
  std::remove(path.c_str());
}

TEST_CASE("measured strips of a linear stress give the statics prediction", "[continuum][predict]") {
  // dem-stress path: strips at y = 0.5 ... 39.5 carrying PF statics; interpolated onto the grid
  // (exact for a linear profile) they must give the scene-stress prediction.
  const Scene scene = walled_scene(Geometry::poiseuille, 40, 0.036, 0);
  std::vector<double> y, sxy, syy;
  for (int k = 0; k < 40; ++k) {
    y.push_back(k + 0.5);
    sxy.push_back(scene.model.phi * 0.036 * (y.back() - 20));
    syy.push_back(1.0);
  }
  const Grid grid = Grid::uniform(0.5, 39.5, 390);
  const StressProfile measured = stress_from_strips(y, sxy, syy).on(grid);
  const StressProfile statics = poiseuille_statics(Grid::uniform(0, 40, 400), scene.model.phi, 0.036);
  for (std::size_t i = 0; i < grid.nodes(); ++i) {
    REQUIRE(measured.mu[i] == Approx(statics.mu[i + 5]).margin(1e-12));
    REQUIRE(measured.shear_sign[i] == statics.shear_sign[i + 5]);
  }
  const auto m = predict_on_stress("ngf", grid, measured, scene.model, "dem-stress");
  CHECK(m.mode == "dem-stress");
  CHECK(m.converged);
}

TEST_CASE("the dynamic transient is recorded on request", "[continuum][predict]") {
  const Scene scene = walled_scene(Geometry::poiseuille, 40, 0.036, 0);
  PredictOptions opt;
  opt.transient_times = {0.1, 1.0, 10.0, 1000.0};
  const auto m = predict_from_scene("ngf-dynamic", scene, 200, opt);
  REQUIRE(m.transient.t.size() == 4);
  REQUIRE(m.transient.fluidity.size() == 4 * m.y.size());
  // By t = 1000 t0 the transient has reached the steady state.
  for (std::size_t i = 0; i < m.y.size(); ++i)
    CHECK(m.transient.fluidity[3 * m.y.size() + i] == Approx(m.fluidity[i]).epsilon(1e-4).margin(1e-9));
}

TEST_CASE("the dynamic transient with a tiny t0 is reported in t_i", "[continuum][predict][extreme]") {
  // t0 = 1e-12 t_i: the transient reaches steady state within ~1e3 t0 = 1e-9 t_i, and the times
  // recorded are the physical ones asked for.
  Scene scene = walled_scene(Geometry::poiseuille, 40, 0.036, 0);
  scene.model.t0 = 1e-12;
  PredictOptions opt;
  opt.transient_times = {1e-12, 1e-9};
  const auto m = predict_from_scene("ngf-dynamic", scene, 200, opt);
  REQUIRE(m.transient.t.size() == 2);
  CHECK(m.transient.t[0] == Approx(1e-12));
  CHECK(m.transient.t[1] == Approx(1e-9));
  for (std::size_t i = 0; i < m.y.size(); ++i)
    CHECK(m.transient.fluidity[m.y.size() + i] == Approx(m.fluidity[i]).epsilon(1e-4).margin(1e-9));
}

TEST_CASE("with the Jop law every model inverts mu(I) in plane shear and keeps g = g_loc", "[continuum][predict]") {
  Scene s;
  s.geometry = Geometry::plane_shear;
  s.name = "jop";
  s.box.height = 20;
  s.model.local_law = "jop";
  s.model.mu_s = 0.26;
  s.model.mu_2 = 0.7;
  s.model.I_0 = 0.3;
  for (double I : {1e-4, 0.01, 0.3, 3.0}) {
    s.drive.inertial_number = I;
    for (const auto& name : {"local", "ngf", "ngf-dynamic"}) {
      const ModelPrediction m = predict_from_scene(model_from_name(name), s, 50);
      INFO(name << " I = " << I << " status " << m.status);
      REQUIRE(m.converged);
      for (double v : m.inertial_number) CHECK(v == Approx(I).epsilon(1e-6));
      // the fluidity is the local one of the imposed I: g = I sqrt(P) / mu, P = 1
      if (!m.fluidity.empty())
        for (std::size_t k = 0; k < m.fluidity.size(); ++k)
          CHECK(m.fluidity[k] == Approx(I / m.mu[k]).epsilon(1e-6));
      CHECK(m.text_parameters.at("local_law") == "jop");
    }
  }
}

TEST_CASE("a Jop-law scene needs mu_2 above mu_s", "[continuum][scene]") {
  CHECK_THROWS_AS(parse_scene("geometry = \"plane_shear\"\n[box]\nheight = 10\n[drive]\ninertial_number = 0.1\n"
                              "[model]\nlocal_law = \"jop\"\nmu_s = 0.3\nmu_2 = 0.2\n",
                              "jop.toml", SceneNeeds{false, true}),
                  InputError);
}

TEST_CASE("on an inclined plane the non-local models stop below a height set by their linear stability",
          "[continuum][predict][inclined]") {
  // Linearised about g = 0 (I = 0), ngf-dynamic and gradient read L^2 u'' = (mu_s - tan theta) u
  // (L = A d, or sqrt(nu) d: the quadratic terms, g^2 / sqrt(P) included, drop out), with u = 0 at
  // the base and u' = 0 at the free surface: the first mode sin(pi y / 2H) can grow for
  // H > H_stop = (pi / 2) L / sqrt(tan theta - mu_s). Measured: where the models' steady state
  // stops being zero, by bisection on H.
  Scene scene;
  scene.geometry = Geometry::inclined_plane;
  scene.drive.angle = 22;
  scene.box.length = 16;
  scene.model.local_law = "jop";
  scene.model.mu_s = 0.2641, scene.model.mu_2 = 0.844, scene.model.I_0 = 0.387;
  scene.model.wall_bc = "zero";
  scene.model.A = 0.8, scene.model.nu = 0.3;
  const double excess = std::tan(22 * M_PI / 180) - scene.model.mu_s;
  for (const char* model : {"ngf-dynamic", "gradient"}) {
    const double L = std::string(model) == "gradient" ? std::sqrt(scene.model.nu) : scene.model.A;
    const double expected = 0.5 * M_PI * L / std::sqrt(excess);
    auto flows = [&](double H) {
      scene.box.height = H;
      const ModelPrediction m = predict_from_scene(model, scene, 400);
      for (double g : m.shear_rate) REQUIRE((std::isfinite(g) && g >= 0));
      return *std::max_element(m.inertial_number.begin(), m.inertial_number.end()) > 0;
    };
    double lo = 0.2 * expected, hi = 5 * expected;
    REQUIRE(!flows(lo));
    REQUIRE(flows(hi));
    while (hi - lo > 1e-3 * expected) {
      const double mid = 0.5 * (lo + hi);
      (flows(mid) ? hi : lo) = mid;
    }
    INFO(model << ": stops below H = " << 0.5 * (lo + hi) << ", linear stability " << expected);
    CHECK(0.5 * (lo + hi) == Approx(expected).epsilon(0.01));
  }
  // the local law: I = I_loc(tan theta) at every depth, the shear rate sqrt(P) I finite at the surface
  scene.box.height = 10;
  const ModelPrediction local = predict_from_scene("local", scene, 200);
  const double I_loc = scene.model.I_0 * excess / (scene.model.mu_2 - std::tan(22 * M_PI / 180));
  for (double I : local.inertial_number) CHECK(I == Approx(I_loc).epsilon(1e-9));
}

TEST_CASE("a model's run time is the median of warm repeats, and the first call's is kept", "[continuum][predict]") {
  // A scripted prediction: the first call reports 1 ms, the repeats 0.1, 0.2, 0.3, 0.1, ... ms.
  int calls = 0;
  auto scripted = [&](double first, double repeat_unit) {
    calls = 0;
    return [&calls, first, repeat_unit] {
      ModelPrediction p;
      p.status = calls == 0 ? "first" : "repeat";
      p.runtime_seconds = calls == 0 ? first : repeat_unit * double(1 + (calls - 1) % 3);
      ++calls;
      return p;
    };
  };
  // repeats until 2 ms are spent: 0.6 ms per three, 1.9 ms after ten, 2.1 ms after eleven
  ModelPrediction p = timed_prediction(scripted(1e-3, 1e-4));
  CHECK(p.status == "first");  // the result is the first call's
  CHECK(p.first_runtime_seconds == 1e-3);
  CHECK(p.runtime_repeats == 11);
  CHECK(calls == 12);
  CHECK(p.runtime_seconds == Approx(2e-4));  // sorted 1 1 1 1 2 2 2 2 3 3 3 (x 0.1 ms)
  // at least five repeats even when they are slow
  p = timed_prediction(scripted(1e-3, 1e-3));
  CHECK(p.runtime_repeats == 5);
  CHECK(p.runtime_seconds == Approx(2e-3));
  // at most 200 repeats
  p = timed_prediction(scripted(1e-3, 1e-9));
  CHECK(p.runtime_repeats == 200);
  // a first call of 10 ms or more is not repeated
  p = timed_prediction(scripted(0.02, 1e-4));
  CHECK(calls == 1);
  CHECK(p.runtime_repeats == 0);
  CHECK(p.runtime_seconds == 0.02);
  CHECK(p.first_runtime_seconds == 0.02);
}

TEST_CASE("a timed prediction is the model's prediction, with its run times in the file", "[continuum][predict][io]") {
  Scene scene = walled_scene(Geometry::poiseuille, 40, 0.036, 0);
  scene.source_text = "geometry = \"poiseuille\"\n";
  const ModelPrediction direct = predict_from_scene("ngf", scene, 200);
  const ModelPrediction timed = timed_prediction([&] { return predict_from_scene("ngf", scene, 200); });
  CHECK(timed.shear_rate == direct.shear_rate);
  CHECK(timed.fluidity == direct.fluidity);
  REQUIRE(timed.runtime_repeats >= 5);
  CHECK(timed.runtime_seconds > 0);
  CHECK(timed.first_runtime_seconds > 0);
  const std::string path = "test_prediction_runtime.h5";
  write_prediction_file(path, scene, "scene-stress", "", {timed}, {});
  const PredictionFile f = read_prediction_file(path);
  REQUIRE(f.models.size() == 1);
  CHECK(f.models[0].runtime_seconds == timed.runtime_seconds);
  CHECK(f.models[0].first_runtime_seconds == timed.first_runtime_seconds);
  CHECK(f.models[0].runtime_repeats == timed.runtime_repeats);
  std::remove(path.c_str());
}

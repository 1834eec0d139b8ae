// compare on a synthetic run generated from a model with noise: the fitted A (ngf) and nu
// (gradient) are recovered within 5% and the generating model scores best; a score counts the
// strips where a model gives no flow and tells a flowing steady state from an arrested or failed
// one; a missing dataset is one clear error.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "compare/compare_run.h"
#include "compare/score.h"
#include "continuum/predict.h"
#include "continuum/scaling_model.h"
#include "synthetic_run.h"

using namespace nlgran;

using nlgran::testing::psg_scene;
using nlgran::testing::synthetic_psg_run;

TEST_CASE("compare recovers A and ranks the generating model first", "[compare]") {
  const double a_true = 0.5;
  const Scene scene = psg_scene(a_true);
  const RunData run = synthetic_psg_run(scene, "ngf", 3);
  const auto r = compare::compare_run(run, scene, continuum::all_model_names(), false, 400);
  REQUIRE(r.fit("A"));
  const compare::ParameterFit& A = *r.fit("A");
  INFO("fitted A = " << A.value << " +- " << A.err << " chi2/dof " << A.chi2_per_dof);
  CHECK(A.ok);
  CHECK(A.value == Approx(a_true).epsilon(0.05));
  double ngf = 0;
  for (const auto& s : r.scores)
    if (s.model == "ngf") ngf = s.I.all;
  for (const auto& s : r.scores) {
    INFO(s.model << " I log-rms " << s.I.all << " (ngf " << ngf << ")");
    if (s.model != "ngf") CHECK(s.I.all > ngf);
  }
  // With 5% noise the generating model's score is the noise: ~0.05 / ln 10 = 0.022.
  CHECK(ngf < 0.04);
}

TEST_CASE("compare recovers the gradient model's nu", "[compare][gradient]") {
  const double nu_true = 0.3;
  const Scene scene = psg_scene(0.8, nu_true);
  const RunData run = synthetic_psg_run(scene, "gradient", 5);
  Scene start = scene;
  start.model.nu = 0.64;  // the fit starts from the default
  const auto r = compare::compare_run(run, start, {"gradient", "ngf"}, false, 400);
  REQUIRE(r.fit("nu"));
  const compare::ParameterFit& nu = *r.fit("nu");
  INFO("fitted nu = " << nu.value << " +- " << nu.err << " chi2/dof " << nu.chi2_per_dof << ": " << nu.status);
  CHECK(nu.ok);
  CHECK(nu.value == Approx(nu_true).epsilon(0.05));
  for (const auto& s : r.fitted_scores)
    if (s.model == "gradient@fitted") CHECK(s.I.all < 0.04);  // the noise, ~0.022
}

TEST_CASE("compare names a missing dataset", "[compare]") {
  RunData run = synthetic_psg_run(psg_scene(0.5), "ngf", 4);
  run.profiles.columns.erase("diffusivity");
  const Scene scene = psg_scene(0.8);
  CHECK_THROWS_WITH(compare::compare_run(run, scene, {"ngf"}, false, 100), "missing dataset /profiles/diffusivity");
}

TEST_CASE("a score counts the strips where the model gives no flow", "[compare]") {
  const Scene scene = psg_scene(0.5);
  const RunData run = synthetic_psg_run(scene, "ngf", 3);  // I > 0 on every strip
  compare::ScoreOptions o;
  o.mu_s = scene.model.mu_s;
  const auto strips = compare::scored_strips(run.profiles, o);

  // The local law stops below yield: its zero strips are the scored strips where its own mu (its
  // wall stress matches the wall velocity, so not quite the DEM's) is below mu_s.
  const ModelPrediction law = continuum::predict_from_scene("local", scene, 3000);
  int below = 0;
  for (std::size_t k : strips) below += compare::model_at(law.y, law.mu, run.profiles.y[k]) < o.mu_s;
  REQUIRE(below > 0);
  REQUIRE(below < int(strips.size()));
  const auto local = compare::score_model(run.profiles, law, o);
  CHECK(local.I.strips == int(strips.size()));
  CHECK(local.I.zero_strips == below);
  CHECK(compare::flowing_steady_state(local));
  // The generating model flows on every strip.
  ModelPrediction ngf = continuum::predict_from_scene("ngf", scene, 3000);
  const auto flowing = compare::score_model(run.profiles, ngf, o);
  CHECK(flowing.I.zero_strips == 0);
  CHECK(flowing.D.zero_strips == 0);
  CHECK(compare::flowing_steady_state(flowing));
  // Arrested (I = D = 0 everywhere) with an "ok" status: not a flowing steady state.
  ModelPrediction arrested = ngf;
  for (auto* v : {&arrested.inertial_number, &arrested.diffusivity}) std::fill(v->begin(), v->end(), 0.0);
  arrested.status = "ok (no flow)";
  const auto stopped = compare::score_model(run.profiles, arrested, o);
  CHECK(stopped.I.zero_strips == int(strips.size()));
  CHECK(stopped.D.zero_strips == int(strips.size()));
  CHECK_FALSE(compare::flowing_steady_state(stopped));
  // A failed solve is not one either, whatever its profile.
  ngf.status = "not steady by t = max_time";
  CHECK_FALSE(compare::flowing_steady_state(compare::score_model(run.profiles, ngf, o)));
  // Where the DEM flows on no scored strip, an arrested prediction cannot be told apart: the
  // status decides.
  RunData still = run;
  for (auto& v : still.profiles.columns.at("inertial_number").value) v = 0;
  const auto unscored = compare::score_model(still.profiles, arrested, o);
  CHECK(unscored.I.strips == 0);
  CHECK(compare::flowing_steady_state(unscored));
}

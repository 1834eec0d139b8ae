// The study's analysis across flows: fitted once over several synthetic flows generated with one
// A, the pooled and the leave-one-out fits recover it and the left-out ngf beats the study's
// scaling constants on the sub-yield I; seeds merge to their mean with the error of their scatter;
// the mean-pressure variant recomputes mu and I from (sigma_xx + sigma_yy) / 2.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/study.h"
#include "synthetic_run.h"

using namespace nlgran;
using nlgran::testing::psg_scene;
using nlgran::testing::synthetic_psg_run;

TEST_CASE("the study's pooled and leave-one-out fits recover the A of every flow", "[study]") {
  const double a_true = 0.5;
  std::vector<compare::StudyRun> runs;
  int seed = 11;
  for (double v : {0.316, 0.5, 0.791}) {
    const Scene s = psg_scene(a_true, 0.64, v);
    runs.push_back({"psg-v" + std::to_string(v), s, synthetic_psg_run(s, "ngf", std::uint64_t(seed++))});
  }
  compare::StudyOptions o;
  o.bootstrap = 200;
  const compare::StudyResult r = compare::analyse_study(runs, o);
  REQUIRE(r.flows.size() == 3);
  REQUIRE(r.stopped.empty());
  const compare::ParameterFit* A = nullptr;
  for (const auto& f : r.pooled_fits)
    if (f.key == "A") A = &f.fit;
  REQUIRE(A);
  CHECK(A->ok);
  CHECK(std::fabs(A->value / a_true - 1) < 0.05);
  for (const auto& f : r.flows) {
    double left_out = NAN;
    for (const auto& [k, v] : f.left_out_parameters)
      if (k == "A") left_out = v;
    INFO(f.name);
    CHECK(std::fabs(left_out / a_true - 1) < 0.05);
  }
  // the honest comparison: ngf with A from the other flows beats the scaling with the study's constants
  double confidence = NAN;
  for (const auto& b : r.beats)
    if (b.x == "ngf@others" && b.y == "scaling@paper") confidence = b.confidence;
  CHECK(confidence > 0.9);
  CHECK(r.claims.size() == 19);
  for (const auto& c : r.claims) {
    INFO(c.id);
    CHECK((c.verdict == "reproduced" || c.verdict == "partly" || c.verdict == "not reproduced" ||
           c.verdict == "not measured"));
    CHECK(c.note.find("tolerance") != std::string::npos);
  }
}

TEST_CASE("seeds of one flow merge to their mean with the error of their scatter", "[study]") {
  auto run = [](double v, double e) {
    RunData d;
    d.profiles.y = {0.5, 1.5};
    d.profiles.columns["mu"] = {{v, v + 1}, {e, e}, {10, 10}};
    d.bulk["mu"] = {v, e};
    d.msd.t = {1, 2};
    d.msd.strips = 2;
    d.msd.value = {v, v, v, v};
    d.stats.wall_seconds = 5;
    return d;
  };
  const RunData a = run(1, 0.1), b = run(2, 0.1), c = run(3, 0.1);
  const RunData m3 = compare::merge_seeds({&a, &b, &c});
  CHECK(m3.profiles.columns.at("mu").value[0] == Approx(2));
  CHECK(m3.profiles.columns.at("mu").value[1] == Approx(3));
  CHECK(m3.profiles.columns.at("mu").err[0] == Approx(1 / std::sqrt(3.0)));  // sd 1 over sqrt 3
  CHECK(m3.profiles.columns.at("mu").count[0] == 30);
  CHECK(m3.bulk.at("mu").value == Approx(2));
  CHECK(m3.msd.value[3] == Approx(2));
  CHECK(m3.stats.wall_seconds == Approx(15));
  // two seeds that agree better than their block errors keep the block errors
  const RunData a2 = run(1, 0.5), b2 = run(1.1, 0.5);
  const RunData m2 = compare::merge_seeds({&a2, &b2});
  CHECK(m2.profiles.columns.at("mu").err[0] == Approx(std::sqrt(0.5 * 0.5 + 0.5 * 0.5) / 2));  // blocks, not 0.05
}

TEST_CASE("the mean-pressure variant recomputes mu and I from (sigma_xx + sigma_yy) / 2", "[study]") {
  RunData d;
  d.profiles.y = {0.5};
  auto put = [&](const char* n, double v) { d.profiles.columns[n] = {{v}, {0.1 * v}, {1}}; };
  put("sigma_xx", 0.8);
  put("sigma_yy", 1.2);
  put("sigma_xy", -0.3);
  put("shear_rate", 0.02);
  put("mu", 0.25);
  put("inertial_number", 0.02 / std::sqrt(1.2));
  const RunData m = compare::with_mean_pressure(d);
  CHECK(m.profiles.columns.at("sigma_yy").value[0] == Approx(1.0));
  CHECK(m.profiles.columns.at("mu").value[0] == Approx(0.3));
  CHECK(m.profiles.columns.at("inertial_number").value[0] == Approx(0.02));
  CHECK(m.profiles.columns.at("mu").err[0] == Approx(0.03));  // relative error kept
}

// nlgran predict SCENE.toml [--from RUN.h5 | --stress FILE] [--models ...] [--grid N] [--convergence] -o PRED.h5
// The continuum models on the stress of a DEM run (dem-stress) or of the scene's statics
// (scene-stress), written to a prediction file (docs/reference.md, "Prediction file").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "apps/commands.h"
#include "apps/prediction_plots.h"
#include "continuum/convergence.h"
#include "continuum/predict.h"
#include "continuum/run_stress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/prediction_file.h"
#include "core/run_file.h"
#include "core/stress_file.h"

namespace nlgran::apps {

namespace {
constexpr double kMaxTransient = 1e6;  // t_i: CVODE's step count stays bounded, the times printable
}

int predict_command(const PredictCliOptions& o) {
  const Scene scene = read_scene(o.scene, SceneNeeds{false, true, o.stress.empty()}, o.set);
  check_output_path(o.output, "prediction file", OutputKind::file, {o.scene, o.from, o.stress});
  if (!o.plots.empty()) check_output_path(o.plots, "plots", OutputKind::directory, {o.scene, o.from, o.stress});
  if (o.transient != 0 && !(o.transient > 0 && o.transient <= kMaxTransient))
  {
    char text[64];
    std::snprintf(text, sizeof text, "%g", o.transient);
    throw InputError("--transient " + std::string(text) + " is out of range (0, 1e6] t_i");
  }
  std::vector<continuum::Model> models;
  try {
    models = continuum::models_from_names(o.models);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--models: ") + e.what());
  }
  const int cells = o.grid > 0 ? o.grid : scene.model.grid;
  continuum::PredictOptions popt;
  if (o.transient > 0)
    for (int k = 0; k < 48; ++k) popt.transient_times.push_back(o.transient * std::pow(10.0, -4.0 + 4.0 * k / 47));

  RunFile run;
  const bool from_run = !o.from.empty();
  if (from_run) {
    run = read_run_file(o.from);
    if (run.geometry != geometry_key(scene.geometry))
      throw InputError(o.from + ": geometry '" + run.geometry + "' differs from the scene's '" +
                       geometry_key(scene.geometry) + "' (" + o.scene + ")");
  }
  // a stress profile from a file: its ends are the walls
  const bool given = !o.stress.empty();
  GivenStress given_stress;
  if (given) given_stress = read_stress_file(o.stress);
  auto run_stress = [&](int n) {
    if (given) try {
        return continuum::stress_of_profile(given_stress.y, given_stress.sigma_xy, given_stress.sigma_yy, n);
      } catch (const std::invalid_argument& e) {
        throw InputError(o.stress + ": " + e.what());
      }
    try {
      return continuum::stress_of_run(run.data.profiles, scene.geometry != Geometry::plane_shear, n);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.from + ": " + e.what());
    }
  };
  const char* mode = given ? "given-stress" : "dem-stress";
  // the stress on the grid once: timed_prediction may repeat a prediction up to 200 times
  std::optional<continuum::RunStress> stress;
  if (from_run || given) stress = run_stress(cells);
  auto predict_one = [&](continuum::Model m) {
    try {
      if (stress)
        return continuum::predict_on_stress(m, stress->grid, stress->stress, scene.model, mode, popt,
                                            stress->dv.empty() ? nullptr : &stress->dv);
      return continuum::predict_from_scene(m, scene, cells, popt);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.scene + ": model " + continuum::model_name(m) + ": " + e.what());
    }
  };
  std::vector<ModelPrediction> predictions;
  for (auto m : models) predictions.push_back(continuum::timed_prediction([&] { return predict_one(m); }));

  std::vector<ConvergenceRow> convergence;
  if (o.convergence) {
    const std::vector<int> grids = {25, 50, 100, 200, 400, 800, 1600, 3200, 6400};
    const bool analytic = !from_run && !given && scene.geometry == Geometry::plane_shear;
    const double imposed = scene.drive.inertial_number;  // PS statics: I uniform, P = 1
    for (auto m : models) {
      auto predict_grid = [&, m](int n) {
        continuum::PredictOptions quiet_opt;
        if (from_run || given) {
          const continuum::RunStress rs = run_stress(n);
          return continuum::predict_on_stress(m, rs.grid, rs.stress, scene.model, mode, quiet_opt);
        }
        return continuum::predict_from_scene(m, scene, n, quiet_opt);
      };
      auto rows = continuum::convergence_study(
          continuum::model_name(m), predict_grid,
          analytic ? std::vector<int>(grids.begin(), grids.end() - 1) : grids,
          analytic ? continuum::AnalyticShearRate([imposed](double) { return imposed; }) : nullptr);
      convergence.insert(convergence.end(), rows.begin(), rows.end());
    }
  }
  write_prediction_file(o.output, scene, given ? "given-stress" : from_run ? "dem-stress" : "scene-stress",
                        given ? o.stress : o.from, predictions, convergence);
  if (!o.plots.empty()) {
    plot::Figures F(o.plots);
    draw_prediction_figures(F, predictions, convergence, from_run ? &run.data.profiles : nullptr);
    if (!F.plotted()) std::fprintf(stderr, "nlgran: warning: gnuplot failed or is missing: the scripts are in %s\n", o.plots.c_str());
  }

  if (!o.quiet) {
    std::printf("%s: %s stress, %d cells -> %s\n", scene.name.c_str(),
                given ? ("the given (" + o.stress + ")").c_str() : from_run ? "DEM" : "scene", cells, o.output.c_str());
    std::printf("%-12s %12s %12s %12s %10s  %s\n", "model", "runtime_s", "I_min", "I_max", "residual", "status");
    for (const auto& p : predictions) {
      const auto [lo, hi] = std::minmax_element(p.inertial_number.begin(), p.inertial_number.end());
      const double res = p.stats.count("residual") ? p.stats.at("residual") : 0.0;
      std::printf("%-12s %12.3g %12.4g %12.4g %10.2g  %s", p.model.c_str(), p.runtime_seconds, *lo, *hi, res,
                  p.status.c_str());
      if (p.parameters.count("wall_shear_stress"))
        std::printf("  (wall shear stress %.6g)", p.parameters.at("wall_shear_stress"));
      std::printf("\n");
    }
    if (!convergence.empty()) {
      std::printf("\nerror against run time (error: max |shear rate - reference| / max |reference|)\n");
      std::printf("%-12s %8s %12s %12s %8s  %s\n", "model", "grid", "runtime_s", "error", "order", "reference");
      for (const auto& r : convergence)
        std::printf("%-12s %8d %12.3g %12.3g %8.2f  %s\n", r.model.c_str(), r.grid, r.runtime_seconds, r.error,
                    r.order, r.reference.c_str());
    }
  }
  return 0;
}

void add_predict_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PredictCliOptions>();
  CLI::App* cmd = app.add_subcommand("predict", "Predict I(y), shear rate, v(y) and D(y) with the continuum models");
  cmd->add_option("scene", opts->scene, "Scene file (TOML); its [model] table gives the parameters")
      ->required()
      ->check(CLI::ExistingFile);
  CLI::Option* from = cmd->add_option("--from", opts->from, "Take the stress profiles mu(y), sigma_yy(y) from this run file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--stress", opts->stress,
                  "Take the stress from a file: CSV with a header y,sigma_xy,sigma_yy or y,mu,pressure, or HDF5 "
                  "with /y and /sigma_xy, /sigma_yy (or /mu, /pressure); its ends are the walls")
      ->check(CLI::ExistingFile)
      ->excludes(from);
  cmd->add_option("--models", opts->models, "Comma-separated: " + continuum::model_list() + " (default: all)")
      ->delimiter(',');
  cmd->add_option("--grid", opts->grid, "Grid cells (default: model.grid of the scene)")->check(CLI::Range(2, kMaxGridCells));
  cmd->add_flag("--convergence", opts->convergence, "Also tabulate error against run time on grids 25 ... 6400");
  cmd->add_option("--transient", opts->transient, "ngf-dynamic: record g(y, t) at 48 log-spaced times up to T t_i")
      ->check(CLI::PositiveNumber);
  cmd->add_option("-o,--output", opts->output, "Prediction file (HDF5)")->required();
  cmd->add_option("--plots", opts->plots,
                  "Also draw the predictions (and the convergence table, the transient) into this folder (PNG, PDF, data, gnuplot scripts)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing on success");
  add_set_option(cmd, opts->set);
  cmd->callback([opts, &action] { action = [opts] { return predict_command(*opts); }; });
}

}  // namespace nlgran::apps

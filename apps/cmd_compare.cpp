// nlgran compare RUN.h5 [--scene SCENE.toml] [--models ...] [--statics] [--grid N] -o REPORT_DIR
// Every model against a DEM run (docs/reference.md, "Compare and report"): report.json, report.md
// and plots.
#include <cmath>
#include <cstdio>

#include "apps/commands.h"
#include "apps/report_writer.h"
#include "compare/compare_run.h"
#include "continuum/predict.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run_file.h"

namespace nlgran::apps {

int compare_command(const CompareOptions& o) {
  check_output_path(o.output, "report directory", OutputKind::directory, {o.run, o.scene});
  const RunFile run = read_run_file(o.run);
  const Scene scene = o.scene.empty() ? parse_scene(run.scene_text, o.run + ":/scene", SceneNeeds{false, true}, o.set)
                                      : read_scene(o.scene, SceneNeeds{false, true}, o.set);
  if (geometry_key(scene.geometry) != run.geometry)
    throw InputError(o.run + ": geometry '" + run.geometry + "' differs from the scene's '" +
                     geometry_key(scene.geometry) + "'");
  std::vector<std::string> models;
  try {
    for (auto m : continuum::models_from_names(o.models)) models.push_back(continuum::model_name(m));
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--models: ") + e.what());
  }
  compare::CompareResult result;
  try {
    result = compare::compare_run(run.data, scene, models, o.statics, o.grid);
  } catch (const std::invalid_argument& e) {
    throw InputError(o.run + ": " + e.what());
  }
  const ReportOutput files = write_report(o.output, result, run, scene);
  if (!files.plotted) std::fprintf(stderr, "nlgran: warning: gnuplot failed or is missing: plots not drawn (scripts kept)\n");
  if (!o.quiet) {
    std::printf("report: %s (and %s, plots in %s/plots)\n", files.markdown.c_str(), files.json.c_str(), o.output.c_str());
    std::printf("%-22s %-13s %8s %8s %8s %8s %12s\n", "model", "mode", "I", "I_below", "I_above", "D", "runtime_s");
    for (const auto* list : {&result.scores, &result.fitted_scores})
      for (const auto& s : *list)
        std::printf("%-22s %-13s %8.3f %8.3f %8.3f %8.3f %12.3g\n", s.model.c_str(), s.mode.c_str(), s.I.all,
                    s.I.below, s.I.above, s.D.all, s.runtime_seconds);
    std::printf("DEM: %.1f s for %.0f t_i; its own error %.3f (I), %.3f (D)   [RMS of log10(model/DEM)]\n",
                result.dem.wall_seconds, result.dem.simulated_time, std::log10(1 + result.dem.I_rel_err),
                std::log10(1 + result.dem.D_rel_err));
    if (run.geometry != "plane_shear") {
      std::printf("fits:");
      for (const auto& f : result.fits) std::printf(" %s = %.3g +- %.2g  ", f.key.c_str(), f.fit.value, f.fit.err);
      std::printf(" A_s = %.3g +- %.2g   B_s = %.3g +- %.2g\n", result.scaling.A_s.value, result.scaling.A_s.err,
                  result.scaling.B_s.value, result.scaling.B_s.err);
    }
    const auto& c = result.checks.values;
    auto get = [&](const char* k) { return c.count(k) ? c.at(k) : NAN; };
    std::printf("checks: D/(d^2 shear rate) above %.3g below %.3g; D/(dv d) above %.3g; caged below %.2f above %.2f\n",
                get("D_over_d2_shear_rate_above"), get("D_over_d2_shear_rate_below"), get("D_over_dv_d_above"),
                get("caged_fraction_below"), get("caged_fraction_above"));
  }
  return 0;
}

void add_compare_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Score every continuum model against a DEM run; write a report");
  cmd->add_option("run", opts->run, "Run file (HDF5) from nlgran run")->required()->check(CLI::ExistingFile);
  cmd->add_option("--scene", opts->scene, "Scene whose [model] table to use (default: the one stored in the run)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--models", opts->models, "Comma-separated: " + continuum::model_list() + " (default: all)")
      ->delimiter(',');
  cmd->add_flag("--statics", opts->statics, "Also run the models on the scene's statics (scene-stress)");
  cmd->add_option("--grid", opts->grid, "Grid cells of the models")->check(CLI::Range(2, kMaxGridCells));
  cmd->add_option("-o,--output", opts->output, "Report directory")->required();
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing on success");
  add_set_option(cmd, opts->set);
  cmd->callback([opts, &action] { action = [opts] { return compare_command(*opts); }; });
}

}  // namespace nlgran::apps

// nlgran demo [-o DIR] [--threads N]: the main job on its default scene (scenes/quick/psg-H20.toml,
// built into the program): run the DEM, predict with every model on the measured stress, compare,
// and say where the report is.
#include <cstdio>

#include "apps/commands.h"
#include "apps/demo_scene.h"
#include "core/atomic_file.h"

namespace nlgran::apps {

namespace {
struct DemoOptions {
  std::string dir = "nlgran-demo";
  int threads = 0;
  bool quiet = false;
};

int demo_command(const DemoOptions& o) {
  check_output_path(o.dir, "demo directory", OutputKind::directory);
  ensure_directory(o.dir);
  const std::string scene = o.dir + "/scene.toml";
  write_text_file(scene, "scene", kDemoSceneText);
  const auto say = [&](const std::string& text) {
    if (!o.quiet) std::printf("%s\n", text.c_str());
  };
  say(std::string("nlgran demo: ") + kDemoSceneSource + " (plane shear with gravity, H = 20) -> " + o.dir + "/");
  say("[1/3] DEM run");
  RunOptions run;
  run.scene = scene;
  run.output = o.dir + "/run.h5";
  run.threads = o.threads;
  run.quiet = o.quiet;
  if (int rc = run_command(run)) return rc;
  say("[2/3] continuum models on the measured stress");
  PredictCliOptions predict;
  predict.scene = scene;
  predict.from = run.output;
  predict.output = o.dir + "/prediction.h5";
  predict.quiet = o.quiet;
  if (int rc = predict_command(predict)) return rc;
  say("[3/3] compare");
  CompareOptions compare;
  compare.run = run.output;
  compare.scene = scene;
  compare.output = o.dir + "/report";
  compare.statics = true;
  compare.quiet = o.quiet;
  if (int rc = compare_command(compare)) return rc;
  say("\ndone: open " + o.dir + "/report/report.md (plots in " + o.dir + "/report/plots, data in " + o.dir +
      "/run.h5 and " + o.dir + "/prediction.h5)");
  return 0;
}
}  // namespace

void add_demo_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "The main job on a small PSG flow: run, predict, compare (~15 s)");
  cmd->add_option("-o,--output", opts->dir, "Directory for the scene, run, prediction and report")->capture_default_str();
  cmd->add_option("--threads", opts->threads, "threads (default: all cores)")->check(CLI::Range(1, max_threads()));
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing but errors");
  cmd->callback([opts, &action] { action = [opts] { return demo_command(*opts); }; });
}

}  // namespace nlgran::apps

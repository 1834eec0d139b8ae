// nlgran run SCENE.toml -o RUN.h5 [--resume] [--threads N] [--quiet] [--progress]
// Checkpoints (RUN.h5.checkpoint) every run.checkpoint_every wall-clock seconds and on
// SIGINT/SIGTERM (then stops with exit code 130); --resume continues from the checkpoint.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "apps/checkpoint_file.h"
#include "apps/commands.h"
#include "apps/configuration_file.h"
#include "apps/progress_line.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run_file.h"
#include "core/scene.h"
#include "dem/feasibility.h"
#include "dem/simulation.h"

namespace nlgran::apps {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) {
  g_stop = true;
}
void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}
bool stop_requested() {
  return g_stop.load();
}
}  // namespace

int run_command(const RunOptions& o) {
  const Scene scene = read_scene(o.scene, SceneNeeds{true, false}, o.set);
  // fail now, not after the run, if the outputs cannot be written
  check_output_path(o.output, "run file", OutputKind::file, {o.scene});
  check_output_path(checkpoint_path(o.output), "checkpoint", OutputKind::file, {o.scene});
  dem::check_feasible(scene);
  // Default threads: all cores, but one per ~800 grains at most: 2 threads made the demo's 422
  // grains slower (18.3 s against 11.8 s) and PSG H = 30 (1232 grains) faster (3.9e7 against
  // 2.9e7 grain-steps/s).
  const double grains_expected = expected_grain_count(scene);
  int threads = o.threads > 0
                    ? o.threads
                    : std::max(1, std::min(omp_get_max_threads(), int(grains_expected / 800)));
  const std::string checkpoint = checkpoint_path(o.output);
  std::optional<StateReader> resume;
  if (o.resume) {
    int saved_threads = 0;
    resume.emplace(read_checkpoint(checkpoint, scene, saved_threads));
    if (o.threads > 0 && o.threads != saved_threads)
      throw InputError(checkpoint + ": written with " + std::to_string(saved_threads) +
                       " threads; resume with the same count (--threads " +
                       std::to_string(saved_threads) +
                       ") for a result identical to an unbroken run");
    threads = saved_threads;
  }
  install_stop_handlers();
  if (o.progress_fd >= 0) std::signal(SIGPIPE, SIG_IGN);  // a study that went away must not kill the run
  auto last_checkpoint = std::chrono::steady_clock::now();
  dem::CheckpointHook hook;
  hook.due = [&] {
    return stop_requested() ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint)
                   .count() >= scene.run.checkpoint_every;
  };
  hook.write = [&](const StateWriter& state) {
    write_checkpoint(checkpoint, scene, threads, state);
    last_checkpoint = std::chrono::steady_clock::now();
  };
  hook.stop = [] { return stop_requested(); };
  ProgressLine line(!o.quiet, o.progress);
  double last_report = -1;
  auto show = [&](const dem::RunProgress& p) {
    line(p);
    if (o.progress_fd < 0) return;
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (now - last_report < 1 && p.phase != "done") return;
    last_report = now;
    char text[128];
    const int n = std::snprintf(text, sizeof text, "%.6f %.1f %s\n", p.fraction, p.seconds_left, p.phase.c_str());
    if (n > 0 && ::write(o.progress_fd, text, std::size_t(n)) < 0) {
    }  // the study only displays it: a closed pipe must not stop the run
  };
  std::string resume_hint = "nlgran run " + o.scene + " -o " + o.output;
  for (const auto& s : o.set) resume_hint += " --set " + s;
  resume_hint += " --resume --threads " + std::to_string(threads);
  RunData data;
  try {
    const auto sim = dem::make_simulation(scene, threads);
    if (resume) {
      try {
        sim->load(*resume);
      } catch (const InputError& e) {
        throw InputError(checkpoint + ": " + e.what());
      }
    } else {
      start_from_initial(*sim, scene);
    }
    data = sim->run(show, hook);
    line.finish();
    try {
      write_run_file(o.output, scene, data);
    } catch (const InputError& e) {
      // the simulation is done: keep it as a checkpoint that --resume turns into the run file
      bool kept = false;
      try {
        StateWriter w;
        sim->save(w);
        write_checkpoint(checkpoint, scene, threads, w);
        kept = true;
      } catch (const InputError&) {
      }
      const bool old = !kept && path_exists(checkpoint);
      throw InputError(std::string(e.what()) +
                       (kept ? "; the finished simulation is in " + checkpoint +
                                   ": free space and write it with: " + resume_hint
                        : old ? "; the last checkpoint " + checkpoint +
                                    " is kept: free space and continue with: " + resume_hint
                              : "; no checkpoint could be written: the simulation is lost"));
    }
  } catch (const RunStopped& e) {
    line.finish();
    if (path_exists(checkpoint))
      std::fprintf(stderr, "nlgran: %s; checkpoint %s; continue with: %s\n", e.what(),
                   checkpoint.c_str(), resume_hint.c_str());
    else
      std::fprintf(stderr,
                   "nlgran: %s, before the first checkpoint: nothing to resume (run it again)\n",
                   e.what());
    return 130;
  }
  std::remove(checkpoint.c_str());  // the run file now holds everything
  for (const auto& w : data.warnings) std::fprintf(stderr, "nlgran: warning: %s\n", w.c_str());
  if (!o.quiet && scene.geometry != Geometry::plane_shear) {
    std::printf(
        "%s: %lld grains + %lld wall grains, %lld steps (dt = %.3g), %.1f s on %d thread%s, %.3g "
        "grain-steps/s\n",
        o.output.c_str(), (long long)data.stats.grains, (long long)data.stats.wall_grains,
        (long long)data.stats.steps, data.stats.dt, data.stats.wall_seconds, data.stats.threads,
        data.stats.threads == 1 ? "" : "s", data.stats.particle_steps_per_second);
    const auto& p = data.profiles;
    const auto& I = p.columns.at("inertial_number");
    const auto& mu = p.columns.at("mu");
    const auto& D = p.columns.at("diffusivity");
    const auto& caged = p.columns.at("caged");
    std::printf("  %6s %8s %10s %10s %10s %6s\n", "y", "mu", "I", "I_err", "D", "caged");
    for (std::size_t k = 0; k < p.y.size(); k += std::max<std::size_t>(1, p.y.size() / 10))
      std::printf("  %6.2f %8.4f %10.3g %10.2g %10.3g %6.0f\n", p.y[k], mu.value[k], I.value[k],
                  I.err[k], D.value[k], caged.value[k]);
  } else if (!o.quiet) {
    const auto& b = data.bulk;
    std::printf(
        "%s: %lld grains, %lld steps (dt = %.3g), %.1f s on %d thread%s, %.3g grain-steps/s\n",
        o.output.c_str(), (long long)data.stats.grains, (long long)data.stats.steps, data.stats.dt,
        data.stats.wall_seconds, data.stats.threads, data.stats.threads == 1 ? "" : "s",
        data.stats.particle_steps_per_second);
    std::printf("  I = %.5g +- %.2g   mu = %.4f +- %.4f   phi = %.4f   sigma_yy = %.4f +- %.4f\n",
                b.at("inertial_number").value, b.at("inertial_number").err, b.at("mu").value,
                b.at("mu").err, b.at("phi").value, b.at("sigma_yy").value, b.at("sigma_yy").err);
    const auto& D = b.at("diffusivity");
    if (std::isfinite(D.value))
      std::printf("  dv = %.4g   D = %.4g +- %.2g (fit over t = %.3g..%.3g t_i)\n", b.at("dv").value, D.value, D.err,
                  data.diffusivity_window.at("t_min"), data.diffusivity_window.at("t_max"));
    else
      std::printf("  dv = %.4g   D: none (no diffusive window: see the warnings)\n", b.at("dv").value);
  }
  return 0;
}

void add_set_option(CLI::App* cmd, std::vector<std::string>& set) {
  cmd->add_option("--set", set,
                  "Override a scene key, table.key=value (repeatable), e.g. --set drive.inertial_number=0.02")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void add_run_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a DEM simulation of a scene and write a run file");
  cmd->add_option("scene", opts->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output, "Run file to write (HDF5)")->required();
  cmd->add_option("--threads", opts->threads,
                  "threads (default: all cores, at most one per 800 grains)")
      ->check(CLI::Range(1, max_threads()));
  cmd->add_flag("--resume", opts->resume,
                "Continue from RUN.h5.checkpoint (same scene and thread count)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing but errors and warnings");
  cmd->add_flag("--progress", opts->progress, "Show progress even when stderr is not a terminal");
  add_set_option(cmd, opts->set);
  cmd->add_option("--progress-fd", opts->progress_fd, "(for nlgran study) progress lines to this file descriptor")
      ->group("");
  cmd->callback([opts, &action] { action = [opts] { return run_command(*opts); }; });
}

}  // namespace nlgran::apps

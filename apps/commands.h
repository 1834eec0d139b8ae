#pragma once
// The subcommands of `nlgran`. Each registers its options on the CLI11 app and returns the
// action to run after parsing. apps/ owns the command line, files and the progress display.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace nlgran::apps {

using Action = std::function<int()>;

/// The hardware threads: the most --threads accepts (more only busy-wait).
int max_threads();

/// The most grid cells a model takes (as the scene's model.grid): 1e5 cells take ~50 MB.
inline constexpr int kMaxGridCells = 100000;

struct RunOptions {
  std::string scene, output;
  int threads = 0;
  bool quiet = false, progress = false, resume = false;
  int progress_fd = -1;  ///< `nlgran study`'s children: "fraction seconds_left phase" lines to this descriptor
  std::vector<std::string> set;  ///< --set table.key=value over the scene's keys
};
struct PredictCliOptions {
  std::string scene, from, stress, output, plots;
  std::vector<std::string> models;
  int grid = 0;
  bool convergence = false, quiet = false;
  double transient = 0;
  std::vector<std::string> set;
};
struct CompareOptions {
  std::string run, scene, output;
  std::vector<std::string> models;
  int grid = 400;
  bool statics = false, quiet = false;
  std::vector<std::string> set;
};

/// --set table.key=value (repeatable) on a command that reads a scene.
void add_set_option(CLI::App* cmd, std::vector<std::string>& set);

/// The subcommands' actions, also composed by `demo`.
int run_command(const RunOptions& o);
int predict_command(const PredictCliOptions& o);
int compare_command(const CompareOptions& o);

void add_run_command(CLI::App& app, Action& action);
void add_fit_local_command(CLI::App& app, Action& action);
void add_predict_command(CLI::App& app, Action& action);
void add_compare_command(CLI::App& app, Action& action);
void add_demo_command(CLI::App& app, Action& action);
void add_study_command(CLI::App& app, Action& action);
void add_scene_command(CLI::App& app, Action& action);
void add_lammps_commands(CLI::App& app, Action& action);

}  // namespace nlgran::apps

// nlgran: one program for demo / run / predict / compare / fit-local / study / scene.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "apps/allocator_tuning.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/provenance.h"

namespace nlgran::apps {
// With OMP_PROC_BIND set, libgomp binds the initial thread to one place before main, and
// omp_get_num_procs() counts only that place's CPUs: the places then tell the cores there are.
int max_threads() { return std::max({1, omp_get_num_procs(), omp_get_num_places()}); }
}  // namespace nlgran::apps

int main(int argc, char** argv) {
  nlgran::apps::keep_heap_slack();
  CLI::App app{"nlgran: DEM simulations and continuum models of dense granular flows", "nlgran"};
  nlgran::set_command_line(argc, argv);
  app.set_version_flag("--version", std::string("nlgran ") + NLGRAN_VERSION + " (commit " + nlgran::build_commit() + ")");
  app.footer(
      "Exit codes: 0 done; 1 an unexpected error; 2 bad input (one line names the file, key, line and "
      "allowed range; nothing written); 3 a simulation that cannot go on (or, for study, a run that failed); "
      "130 stopped by SIGINT/SIGTERM (a checkpoint says how to resume).");
  app.require_subcommand(1);
  nlgran::apps::Action action;
  nlgran::apps::add_demo_command(app, action);
  nlgran::apps::add_run_command(app, action);
  nlgran::apps::add_predict_command(app, action);
  nlgran::apps::add_compare_command(app, action);
  nlgran::apps::add_fit_local_command(app, action);
  nlgran::apps::add_study_command(app, action);
  nlgran::apps::add_scene_command(app, action);
  nlgran::apps::add_lammps_commands(app, action);
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::fprintf(stderr, "nlgran: error: unknown command '%s' (commands: %s; see nlgran --help)\n",
                 argv[1], names.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "nlgran: error: %s (see nlgran --help)\n", e.what());
    return 2;
  }
  try {
    return action ? action() : 0;
  } catch (const nlgran::InputError& e) {
    std::fprintf(stderr, "nlgran: error: %s\n", e.what());
    return 2;
  } catch (const nlgran::SimulationError& e) {
    std::fprintf(stderr, "nlgran: simulation stopped: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nlgran: error: %s\n", e.what());
    return 1;
  }
}

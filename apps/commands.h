#pragma once
// The subcommands of `nlgran`. Each registers its options on the CLI11 app and returns the
// action to run after parsing. apps/ owns the command line, files and the progress display.
#include <CLI/CLI.hpp>

#include <functional>

namespace nlgran::apps {

using Action = std::function<int()>;

void add_run_command(CLI::App& app, Action& action);
void add_fit_local_command(CLI::App& app, Action& action);
void add_predict_command(CLI::App& app, Action& action);

}  // namespace nlgran::apps

#pragma once
// Writes a comparison (compare/compare_run.h) as REPORT_DIR/report.json, report.md and
// plots/*.png, each plot with its data (.dat) and gnuplot script (.gp) beside it so that a user can
// restyle it (`gnuplot NAME.gp` in plots/). The JSON schema is in the README.
#include <string>
#include <vector>

#include "compare/compare_run.h"
#include "core/run_file.h"

namespace nlgran::apps {

struct ReportOutput {
  std::string json, markdown;
  std::vector<std::string> plots;
  bool plotted = true;  ///< false when gnuplot was not found or failed (scripts are kept)
};

ReportOutput write_report(const std::string& dir, const compare::CompareResult& result, const RunFile& run,
                          const Scene& scene);

}  // namespace nlgran::apps

#pragma once
// Writes a study (compare/study.h) as OUT_DIR/study.md, study.json, figures/ (each figure as PNG
// and PDF with its data and gnuplot script: `gnuplot NAME.gp` in figures/ redraws it) and
// reports/NAME/ (the per-run report of `nlgran compare` for every flow that is not plane shear).
#include <string>
#include <vector>

#include "compare/study.h"
#include "core/run_data.h"

namespace nlgran::apps {

struct StudyRunInfo {
  std::string name, scene_path, run_path, key;
  bool reused = false;  ///< finished before this invocation
  std::string geometry;
  RunStats stats;
  bool steady = true;
  std::string studied_as;  ///< the flow (or merged seeds) it is part of
};

struct StudyOutput {
  std::string markdown, json;
  std::vector<std::string> figures;
  bool plotted = true;
};

StudyOutput write_study(const std::string& dir, const compare::StudyResult& result, const std::vector<StudyRunInfo>& info);

}  // namespace nlgran::apps

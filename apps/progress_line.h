#pragma once
// The progress display of a long run: one line rewritten in place on a terminal; on a pipe or
// log, nothing (or a line every 30 s when asked with --progress).
#include "dem/run_progress.h"

namespace nlgran::apps {

class ProgressLine {
 public:
  /// `enabled`: false for --quiet. `force`: print even when stderr is not a terminal.
  ProgressLine(bool enabled, bool force);
  void operator()(const dem::RunProgress& p);
  void finish();

 private:
  bool enabled_, terminal_;
  double last_log_ = -1e9;
  bool dirty_ = false;
};

}  // namespace nlgran::apps

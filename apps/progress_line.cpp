#include "apps/progress_line.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace nlgran::apps {

namespace {
std::string duration(double s) {
  char buf[32];
  if (s < 90) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 5400) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", double(int(s / 60)), s - 60 * int(s / 60));
  else std::snprintf(buf, sizeof buf, "%.0fh%02.0fm", double(int(s / 3600)), (s - 3600 * int(s / 3600)) / 60);
  return buf;
}
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressLine::ProgressLine(bool enabled, bool force)
    : enabled_(enabled && (force || ::isatty(2))), terminal_(::isatty(2)) {}

void ProgressLine::operator()(const dem::RunProgress& p) {
  if (!enabled_) return;
  if (!terminal_) {
    if (now() - last_log_ < 30 && p.phase != "done") return;
    last_log_ = now();
  }
  std::fprintf(stderr, "%s%-11s %5.1f%%  t = %.1f t_i  %.3g grain-steps/s  %s left%s",
               terminal_ ? "\r" : "", p.phase.c_str(), 100 * p.fraction, p.simulated_time,
               p.particle_steps_per_second, duration(p.seconds_left).c_str(),
               terminal_ ? "\033[K" : "\n");
  std::fflush(stderr);
  dirty_ = terminal_;
}

void ProgressLine::finish() {
  if (dirty_) std::fputc('\n', stderr);
  dirty_ = false;
}

}  // namespace nlgran::apps

#pragma once
// Progress of a run, reported to whoever drives it (apps/ shows it; dem/ never prints).
#include <functional>
#include <string>

namespace nlgran::dem {

struct RunProgress {
  std::string phase;            ///< "compaction", "warmup", "measurement"
  double fraction = 0;          ///< of the whole run, 0..1
  double simulated_time = 0;    ///< t_i since the start
  double particle_steps_per_second = 0;
  double seconds_left = 0;
};

using ProgressCallback = std::function<void(const RunProgress&)>;

}  // namespace nlgran::dem

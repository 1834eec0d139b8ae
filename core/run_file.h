#pragma once
// The run file (HDF5, DESIGN 2.2), written atomically: to a temporary name beside the target,
// then renamed, so a reader never sees a half-written file.
//   /            attrs format = "nlgran-run-1", geometry, scene (TOML text), version
//   /run         attrs steps, grains, wall_grains, dt, simulated_time, measured_time,
//                wall_seconds, threads, particle_steps_per_second
//   /profiles    y, <name>, <name>_err, <name>_count
//   /msd         t, value [strip x lag], count, alpha and alpha_err [strip x lag] (local
//                exponent and its error from the origin groups), bulk_value, bulk_count
//   /bulk        (PS) scalar datasets <name>, <name>_err; attrs diffusivity_t_min/_t_max
//   /steadiness  attrs steady, <series>_mean, _change, _change_err (dem/steadiness.h)
//   /series      t and the time series
#include <string>

#include "core/run_data.h"
#include "core/scene.h"

namespace nlgran {

inline constexpr const char* kRunFormat = "nlgran-run-1";

void write_run_file(const std::string& path, const Scene& scene, const RunData& data);

namespace h5 {
class Handle;
}
/// The root attributes every nlgran HDF5 file carries: format, geometry, scene (TOML), name, version.
void write_file_header(h5::Handle& root, const std::string& format, const Scene& scene);

struct RunFile {
  std::string path;
  std::string geometry;
  std::string scene_text;
  std::string version;  ///< of the program that wrote it
  RunData data;
};

/// Read a run file; a missing or malformed dataset is one InputError naming file and dataset.
RunFile read_run_file(const std::string& path);

}  // namespace nlgran

#pragma once
// The run file (HDF5, docs/reference.md, "Run file"), written atomically: to a temporary name
// beside the target, then renamed, so a reader never sees a half-written file.
//   /            attrs format = "nlgran-run-2", units, threads, geometry, scene (TOML text), name,
//                version, commit, command, date
//   /run         attrs steps, grains, wall_grains, dt, simulated_time, measured_time,
//                wall_seconds, threads, particle_steps_per_second
//   /profiles    y (dimension scale of every profile), <name>, <name>_err, <name>_count; the
//                flags diffusive and caged as int8 0/1 alone
//   /msd         t, value [strip x lag], count, alpha and alpha_err [strip x lag] (local
//                exponent and its error from the origin groups), bulk_value, bulk_count
//   /bulk        (PS) scalar datasets <name>, <name>_err; attrs diffusivity_t_min/_t_max
//   /steadiness  attrs steady, <series>_mean, _change, _change_err (dem/steadiness.h)
//   /series      t (dimension scale) and the time series
// Every dataset has the attributes units and description (core/quantities.h); strings are
// variable-length UTF-8.
#include <string>

#include "core/quantities.h"
#include "core/run_data.h"
#include "core/scene.h"

namespace nlgran {

inline constexpr const char* kRunFormat = "nlgran-run-2";
/// Version 1 (nlgran 0.1): flags as floats with _err and _count, series/mu for mu_contact,
/// fixed-length strings, no units: still read.
inline constexpr const char* kRunFormatV1 = "nlgran-run-1";

void write_run_file(const std::string& path, const Scene& scene, const RunData& data);

namespace h5 {
class Handle;
}
/// The root attributes every nlgran HDF5 file carries: format, units (the unit system),
/// threads, geometry, scene (TOML), name, version, commit, command, date.
void write_file_header(h5::Handle& root, const std::string& format, const Scene& scene, int threads);
/// Gives every dataset of group `g` (named `group` in the file's table) its units and description.
using QuantityLookup = std::optional<Quantity> (*)(const std::string& group, const std::string& name);
void describe_group(h5::Handle& g, const std::string& group, QuantityLookup lookup);
/// Makes `scale` a dimension scale (labelled) and attaches it to dimension `dim` of `datasets`.
void attach_to_scale(h5::Handle& g, const std::string& scale, const std::string& label,
                     const std::vector<std::string>& datasets, unsigned dim);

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

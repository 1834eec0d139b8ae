#pragma once
// What a DEM run measures, as plain tables: the content of a run file (docs/reference.md, "Run
// file"). Profiles are over strips of width bin_width; y is the strip centre (walled flows:
// relative to the bottom wall line; PS: in the periodic cell). Every value has an error bar from
// block averaging and the count of samples behind it.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace nlgran {

struct ProfileColumn {
  std::vector<double> value, err;
  std::vector<std::int64_t> count;  ///< samples behind each value (grain-samples, grain-origins)
};

struct ProfileTable {
  std::vector<double> y;
  std::map<std::string, ProfileColumn> columns;
};

struct ScalarWithError {
  double value = 0, err = 0;
};

/// Mean square displacement of unwrapped y per strip of origin, on log-spaced lags.
struct MsdTable {
  std::vector<double> t;                ///< lags, t_i
  int strips = 0;
  std::vector<double> value;            ///< [strip * lags + lag]
  std::vector<std::int64_t> count;      ///< grain-origin pairs behind each value
  std::vector<double> bulk_value;       ///< all grains, [lag]
  std::vector<std::int64_t> bulk_count;
  std::vector<double> alpha, alpha_err;  ///< local exponent d ln MSD / d ln t and its error, [strip * lags + lag]
};

/// The drift of a time series over the measurement (dem/steadiness.h).
struct SeriesTrend {
  static constexpr double kSteadyErrors = 4.0;  ///< a change within this many errors is steady
  double mean = 0;
  double change = 0, change_err = 0;  ///< fitted change over the measurement and its error
  bool steady = true;                 ///< within_errors(), as measured
  bool within_errors() const { return std::fabs(change) <= kSteadyErrors * change_err; }
};

struct RunStats {
  std::int64_t steps = 0;
  std::int64_t grains = 0;
  std::int64_t wall_grains = 0;
  double dt = 0;
  double simulated_time = 0;  ///< t_i, whole run (compaction, warm-up and measurement)
  double measured_time = 0;   ///< t_i of the measurement
  double wall_seconds = 0;
  int threads = 1;                 ///< nlgran: the engine's threads; LAMMPS: MPI processes
  double particle_steps_per_second = 0;
  std::string engine = "nlgran";   ///< the engine that simulated the run: nlgran or lammps
};

struct RunData {
  ProfileTable profiles;
  MsdTable msd;
  std::map<std::string, ScalarWithError> bulk;          ///< PS: whole-cell values
  std::map<std::string, std::vector<double>> series;    ///< time series, same length, with "t"
  std::map<std::string, double> diffusivity_window;     ///< bulk fit: t_min, t_max
  RunStats stats;
  std::map<std::string, SeriesTrend> steadiness;  ///< trends of the series that set the flow
  bool steady = true;                             ///< every one within its errors
  std::vector<std::string> warnings;
  /// Optional (measure.trajectory_every > 0): complete configurations, every grain (flowing,
  /// then wall grains) by grain id: t and height (PS: the cell height; else 0) [frame]; x, y, vx,
  /// vy, omega [frame * grains + id] (x wrapped into [0, L); y from the profile origin); diameter
  /// and kind (0 flowing, 1 bottom wall or base, 2 top wall) [id]; length L.
  std::vector<double> trajectory_t, trajectory_x, trajectory_y, trajectory_vx, trajectory_vy, trajectory_omega;
  std::vector<double> trajectory_height, trajectory_diameter;
  std::vector<std::int8_t> trajectory_kind;
  std::int64_t trajectory_grains = 0;
  double trajectory_length = 0;
  /// Optional (measure.cage_events): cage escapes, t, grain id, y.
  std::vector<double> event_t, event_y;
  std::vector<std::int64_t> event_grain;
};

}  // namespace nlgran

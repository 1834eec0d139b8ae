#pragma once
// What every dataset of nlgran's files means: its units and a one-line description, written as
// the attributes `units` and `description` of each dataset, and read by the Python module. One
// table for the run file and the prediction file, so a quantity has one name and one meaning.
//
// Units are those of the geometry (core/units.h): d the mean grain diameter, rho = 1 the 2D
// grain density (mass per area), P the pressure unit (the wall pressure P_w; on an inclined plane
// rho g d), t_i = d sqrt(rho / P); "1" for a pure number, "count" for a number of samples.
#include <optional>
#include <string>

namespace nlgran {

struct Quantity {
  std::string units;
  std::string description;
};

/// The units system, as written at the root of every file (attribute `units`).
extern const char* const kUnitSystem;

/// A dataset of a run file (`group` without slashes: profiles, msd, bulk, series, trajectory,
/// events), its `_err` and `_count` companions included; nullopt for a name not in the table.
std::optional<Quantity> run_quantity(const std::string& group, const std::string& name);

/// A dataset of a prediction file: a model's profile (group "models"), its transient
/// ("transient") or the convergence table ("convergence").
std::optional<Quantity> prediction_quantity(const std::string& group, const std::string& name);

/// Profile columns that are yes/no flags (stored as integers 0/1, without error or count).
bool is_flag_column(const std::string& name);

}  // namespace nlgran

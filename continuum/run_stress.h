#pragma once
// The stress a DEM run measured, as the input of the continuum models (mode "dem-stress"): the
// strips' sigma_xy and sigma_yy interpolated onto a uniform grid spanning the strips (from the
// lower edge of the first to the upper edge of the last; not below the bottom wall line), and the
// velocity fluctuation dv on the same nodes when the run has it.
#include <string>
#include <vector>

#include "continuum/grid.h"
#include "continuum/stress_profile.h"
#include "core/run_data.h"

namespace nlgran::continuum {

struct RunStress {
  Grid grid;
  StressProfile stress;
  std::vector<double> dv;  ///< empty if the run has no dv profile
};

/// Throws std::invalid_argument naming the missing or malformed profile.
RunStress stress_of_run(const ProfileTable& profiles, bool walled, int cells);

/// A stress profile given at points y (from a file, from Python: mode "given-stress"): on a uniform
/// grid from the first to the last point, which are the walls. Throws std::invalid_argument.
RunStress stress_of_profile(const std::vector<double>& y, const std::vector<double>& sigma_xy,
                            const std::vector<double>& sigma_yy, int cells);

}  // namespace nlgran::continuum

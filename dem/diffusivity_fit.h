#pragma once
// Diffusivity from a mean square displacement curve (DESIGN 1.3).
//
// Local exponent alpha(t) = d ln Delta^2 / d ln t (centred differences on the log-spaced lags).
// Diffusive window: the latest contiguous run of lags (at least 3) where |alpha - 1| <= tolerance,
// t |shear_rate| >= min_strain and sqrt(Delta^2) <= max_displacement (well below the distance to
// the walls). Fit Delta^2 = 2 D t + c by least squares weighted by 1/Delta^4 (relative errors);
// the intercept absorbs a ballistic or caged offset. Error: the same fit repeated on each group
// of origins, err = std / sqrt(groups).
// Caging: alpha_min = the smallest alpha between the end of the ballistic regime (first lag with
// alpha < 1.5) and the start of the diffusive window; caged when alpha_min < caging_alpha.
#include <limits>
#include <vector>

namespace nlgran::dem {

struct DiffusivityCriteria {
  double shear_rate = 0;  ///< |shear rate| of the strip; 0 = unknown (no strain criterion)
  double min_strain = 0.1;
  double max_displacement = std::numeric_limits<double>::infinity();
  double slope_tolerance = 0.25;
  double caging_alpha = 0.5;
};

struct DiffusivityFit {
  double value = 0, err = 0;
  double t_min = 0, t_max = 0;  ///< fit window
  int lags_used = 0;
  bool diffusive = false;       ///< a window meeting the criteria was found
  double alpha_min = 1;
  bool caged = false;
};

/// Local exponent of a curve on log-spaced t (NaN where undefined).
std::vector<double> local_exponent(const std::vector<double>& t, const std::vector<double>& msd);

DiffusivityFit fit_diffusivity(const std::vector<double>& t, const std::vector<double>& msd,
                               const std::vector<std::vector<double>>& group_msd,
                               const DiffusivityCriteria& criteria);

}  // namespace nlgran::dem

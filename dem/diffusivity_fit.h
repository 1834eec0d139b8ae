#pragma once
// Diffusivity from a mean square displacement curve (docs/measurements.md).
//
// Local exponent alpha(t) = d ln Delta^2 / d ln t (centred differences on the log-spaced lags).
// Diffusive window: the latest contiguous run of lags (at least 3) where |alpha - 1| <= tolerance,
// t |shear_rate| >= min_strain and sqrt(Delta^2) <= max_displacement (well below the distance to
// the walls). Fit Delta^2 = 2 D t + c by least squares weighted by 1/Delta^4 (relative errors);
// the intercept absorbs a ballistic or caged offset. Error: the same fit repeated on each group
// of origins, err = std / sqrt(groups).
// Statistics: alpha(t) of every group of origins (groups are contiguous stretches of the run)
// gives alpha's error, std / sqrt(groups). The curve is trusted up to max_trusted_lag (a tenth of
// the measurement: at longer lags fewer than ten independent intervals remain and alpha wanders;
// the error itself is no end criterion, since creep is intermittent and its groups differ at
// every lag) and while sqrt(Delta^2) <= max_displacement (beyond, a wall confines the grains and
// Delta^2 saturates). The diffusive window, the onset and the caging only use trusted lags.
// Onset of diffusion: the earliest lag from which alpha is within onset_tolerance of 1, within
// its errors (|alpha - 1| <= onset_tolerance + 2 err), at every later trusted lag (NaN if the last
// trusted lag is not diffusive); stored as a time and a strain.
// Caging: alpha_min = the smallest exponent over a decade of lags, ln(Delta^2(t sqrt10) /
// Delta^2(t / sqrt10)) / ln 10, centred between the end of the ballistic regime (first lag with
// alpha < 1.5) and the onset (or the last trusted lag), with its error from the groups; caged
// when alpha_min is significantly below caging_alpha (alpha_min + 2 err < caging_alpha) while the
// grains are still inside a cage (Delta^2 < cage_msd_limit d^2 there): a plateau, not a slow
// approach to alpha = 1. (The local alpha of neighbouring lags is too noisy for a minimum: the
// smallest of ten values of error 0.15 lies ~0.2 below the truth.)
#include <limits>
#include <vector>

namespace nlgran::dem {

struct DiffusivityCriteria {
  double shear_rate = 0;  ///< |shear rate| of the strip; 0 = unknown (no strain criterion)
  double min_strain = 0.1;
  double max_displacement = std::numeric_limits<double>::infinity();
  double slope_tolerance = 0.25;
  double caging_alpha = 0.5;
  double onset_tolerance = 0.1;
  double max_trusted_lag = std::numeric_limits<double>::infinity();  ///< t_i
  double cage_msd_limit = 0.25;
};

struct DiffusivityFit {
  double value = 0, err = 0;
  double t_min = 0, t_max = 0;  ///< fit window
  int lags_used = 0;
  bool diffusive = false;       ///< a window meeting the criteria was found
  double alpha_min = 1, alpha_min_err = 0;
  double alpha_min_time = std::numeric_limits<double>::quiet_NaN();
  bool caged = false;
  std::vector<double> alpha, alpha_err;  ///< local exponent per lag and its error (NaN where undefined)
  double trusted_until = 0;              ///< last trusted lag (t_i)
  double onset_time = std::numeric_limits<double>::quiet_NaN();

  /// A diffusivity to report: a diffusive window and a positive fit (otherwise NaN is reported,
  /// not the fallback fit over the last lags: a strip caged in a wall's roughness gave D < 0).
  bool estimated() const { return diffusive && value > 0; }
};

/// Local exponent of a curve on log-spaced t (NaN where undefined).
std::vector<double> local_exponent(const std::vector<double>& t, const std::vector<double>& msd);

DiffusivityFit fit_diffusivity(const std::vector<double>& t, const std::vector<double>& msd,
                               const std::vector<std::vector<double>>& group_msd,
                               const DiffusivityCriteria& criteria);

}  // namespace nlgran::dem

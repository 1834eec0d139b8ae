#pragma once
// Is a run steady? The time series of the quantities that set the flow (PS: cell height, sigma_yy,
// mu, kinetic energy; walled: wall separation, top-wall stress ratio, kinetic energy, mean v_x)
// are cut into 10 blocks over the measurement; a straight line through the block means gives the
// change over the measurement and its error (from the blocks' scatter about the line, 8 degrees
// of freedom). A series is steady when |change| <= 4 errors (a 0.4% false alarm per series for
// independent blocks); the run is steady when all its series are.
#include <map>
#include <string>
#include <vector>

#include "core/run_data.h"

namespace nlgran::dem {

/// The trends of `names` among `series` (each of the length of series["t"]); absent names and
/// series shorter than 2 blocks are skipped.
std::map<std::string, SeriesTrend> series_trends(const std::map<std::string, std::vector<double>>& series,
                                                 const std::vector<std::string>& names, int blocks = 10);

/// Every trend within 4 errors.
bool steady(const std::map<std::string, SeriesTrend>& trends);

/// One warning per series that is not steady.
void add_steadiness_warnings(const std::map<std::string, SeriesTrend>& trends, std::vector<std::string>& warnings);

}  // namespace nlgran::dem

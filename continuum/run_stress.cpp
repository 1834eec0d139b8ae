#include "continuum/run_stress.h"

#include "continuum/interpolate.h"

#include <algorithm>
#include <stdexcept>

namespace nlgran::continuum {

RunStress stress_of_run(const ProfileTable& p, bool walled, int cells) {
  for (const char* key : {"sigma_xy", "sigma_yy"})
    if (!p.columns.count(key)) throw std::invalid_argument(std::string("missing dataset /profiles/") + key);
  if (p.y.size() < 2) throw std::invalid_argument("/profiles/y has fewer than 2 strips");
  const StressProfile measured = stress_from_strips(p.y, p.columns.at("sigma_xy").value, p.columns.at("sigma_yy").value);
  const double w = p.y[1] - p.y[0];
  double bottom = p.y.front() - 0.5 * w;
  const double top = p.y.back() + 0.5 * w;
  if (walled) bottom = std::max(bottom, 0.0);
  RunStress out{Grid::uniform(bottom, top, cells), {}, {}};
  out.stress = measured.on(out.grid);
  if (p.columns.count("dv"))
    for (double y : out.grid.y()) out.dv.push_back(interpolate_linear(p.y, p.columns.at("dv").value, y));
  return out;
}

RunStress stress_of_profile(const std::vector<double>& y, const std::vector<double>& sigma_xy,
                            const std::vector<double>& sigma_yy, int cells) {
  const StressProfile given = stress_from_strips(y, sigma_xy, sigma_yy);
  RunStress out{Grid::uniform(given.y.front(), given.y.back(), cells), {}, {}};
  out.stress = given.on(out.grid);
  return out;
}

}  // namespace nlgran::continuum

#include "dem/configuration.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace nlgran::dem {

void set_grains(const Configuration& c, Grains& g) {
  const std::size_t n = c.size();
  auto fail = [&](std::size_t i, const std::string& what) {
    std::ostringstream o;
    o << c.source << ": grain " << i + 1 << " of " << n << ": " << what;
    throw InputError(o.str());
  };
  if (n == 0) throw InputError(c.source + ": no grains");
  for (auto* v : {&c.y, &c.vx, &c.vy, &c.omega, &c.diameter})
    if (v->size() != n) throw InputError(c.source + ": the grain arrays differ in length");
  if (c.kind.size() != n) throw InputError(c.source + ": the grain arrays differ in length");
  if (!(c.length > 0) || !std::isfinite(c.length)) throw InputError(c.source + ": the box length is not positive");
  g.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && c.kind[i] < c.kind[i - 1])
      fail(i, "the grains are not in the order flowing, bottom wall, top wall");
    if (c.kind[i] < Configuration::flowing || c.kind[i] > Configuration::top_wall) fail(i, "an unknown kind");
    for (double v : {c.x[i], c.y[i], c.vx[i], c.vy[i], c.omega[i], c.diameter[i]})
      if (!std::isfinite(v)) fail(i, "a value that is not finite");
    if (!(c.diameter[i] > 0 && c.diameter[i] <= 10)) fail(i, "a diameter outside (0, 10] d");
    if (c.x[i] < 0 || c.x[i] >= c.length) fail(i, "x outside [0, L)");
    g.x[i] = c.x[i], g.y[i] = c.y[i], g.vx[i] = c.vx[i], g.vy[i] = c.vy[i], g.omega[i] = c.omega[i];
    g.set_diameter(i, c.diameter[i]);
    if (c.kind[i] != Configuration::flowing) g.inv_mass[i] = 0, g.inv_inertia[i] = 0, g.omega[i] = 0;
  }
}

}  // namespace nlgran::dem

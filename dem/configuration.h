#pragma once
// A configuration of grains given from outside the packing: what `run.initial` starts from (an
// nlgran run file's trajectory frame or a LAMMPS data file) and what the LAMMPS bridge replays
// its dumps on. Grains in order: the flowing grains, then the bottom wall's (or the inclined
// plane's base), then the top wall's; diameters in d, velocities and spins as they are (a
// configuration taken from a sheared flow keeps its flow; nothing is added to it).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/grains.h"

namespace nlgran::dem {

struct Configuration {
  enum Kind : std::int8_t { flowing = 0, bottom_wall = 1, top_wall = 2 };

  std::string source;   ///< where it came from (messages)
  double length = 0;    ///< L, periodic in x
  double height = 0;    ///< PS: the cell height (periodic in y); other geometries: unused
  double time = 0;      ///< t_i of the frame it was taken from (0: none)
  std::vector<double> x, y, vx, vy, omega, diameter;
  std::vector<std::int8_t> kind;

  std::size_t size() const { return x.size(); }
  std::size_t count(Kind k) const {
    std::size_t n = 0;
    for (std::int8_t v : kind) n += v == k;
    return n;
  }
  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &vx, &vy, &omega, &diameter}) v->assign(n, 0.0);
    kind.assign(n, flowing);
  }
};

/// The grains of `c` into `g` (positions, velocities, spins, diameters and the masses of disks of
/// density 1); wall grains get inverse mass and inertia 0 (their geometry moves them). Throws
/// InputError naming c.source: no grains, kinds out of order, a value not finite, a diameter not
/// in (0, 10] d, a position outside [0, L) in x.
void set_grains(const Configuration& c, Grains& g);

}  // namespace nlgran::dem

#pragma once
// A loose random packing without overlaps: diameters uniform in [(1-p)d, (1+p)d] until the grain
// area reaches `packing_fraction` L H, positions random, then overlaps removed by growing the
// grains from half size while pushing overlapping pairs apart (1200-2600 sweeps at 0.80 for 400 to 58 000 grains);
// a placement that jams is drawn again (up to five times).
#include <cstdint>
#include <functional>
#include <random>

#include "dem/grains.h"
#include "dem/neighbor_list.h"

namespace nlgran::dem {

struct PackingRequest {
  double length = 0, height = 0;  ///< region L x H (y from y_min)
  double y_min = 0;
  bool periodic_y = true;          ///< false: grains kept inside [y_min + a, y_min + H - a]
  double packing_fraction = 0.8;
  double polydispersity = 0.2;
  std::function<bool()> stop;  ///< asked every sweep: true throws RunStopped
};

/// Fill `grains` (resized) with a loose packing; velocities zero. Throws InputError (naming the
/// scene keys) if the overlaps cannot be removed (packing fraction too close to jamming).
void generate_loose_packing(const PackingRequest& request, std::mt19937_64& rng, Grains& grains);

}  // namespace nlgran::dem

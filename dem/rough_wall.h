#pragma once
// A rough wall (docs/reference.md, "Physics as built"): a row of aligned, touching grains of mean
// diameter 2d with the scene's polydispersity, closing on itself over the periodic length L.
// Diameters are drawn uniformly in [(1-p) 2d, (1+p) 2d] until their sum passes L, then all scaled
// by one factor so that they sum to L exactly; centres on the wall line, each touching its
// neighbours.
#include <random>
#include <vector>

namespace nlgran::dem {

struct RoughWallGrain {
  double x, diameter;
};

std::vector<RoughWallGrain> rough_wall(double length, double polydispersity, std::mt19937_64& rng);

}  // namespace nlgran::dem

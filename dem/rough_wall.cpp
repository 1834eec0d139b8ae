#include "dem/rough_wall.h"

#include <stdexcept>

namespace nlgran::dem {

std::vector<RoughWallGrain> rough_wall(double length, double polydispersity, std::mt19937_64& rng) {
  if (!(length >= 4)) throw std::invalid_argument("a rough wall needs L >= 4 d");
  std::uniform_real_distribution<double> dist(2 * (1 - polydispersity), 2 * (1 + polydispersity));
  std::vector<double> d;
  double sum = 0;
  while (sum < length) {
    d.push_back(dist(rng));
    sum += d.back();
  }
  // drop the last one if that brings the sum closer to L
  if (d.size() > 2 && (sum - length) > 0.5 * d.back()) sum -= d.back(), d.pop_back();
  const double scale = length / sum;
  std::vector<RoughWallGrain> out;
  double x = 0;
  for (double di : d) {
    const double s = di * scale;
    out.push_back({x + 0.5 * s, s});
    x += s;
  }
  return out;
}

}  // namespace nlgran::dem

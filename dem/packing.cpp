#include "dem/packing.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace nlgran::dem {

void generate_loose_packing(const PackingRequest& req, std::mt19937_64& rng, Grains& grains) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double target_area = req.packing_fraction * req.length * req.height;
  std::vector<double> diameters;
  double area = 0;
  while (area < target_area) {
    const double d = 1.0 + req.polydispersity * (2 * unit(rng) - 1);
    diameters.push_back(d);
    area += units::disk_area(d);
  }
  const std::size_t n = diameters.size();
  grains.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    grains.set_diameter(i, diameters[i]);
    grains.x[i] = req.length * unit(rng);
    grains.y[i] = req.y_min + req.height * unit(rng);
  }

  const BoxImages box{req.length, req.height, req.periodic_y, 0.0};
  std::vector<double> scaled(n), shift_x(n), shift_y(n);
  NeighborList list;
  // The list holds every pair closer than a_i + a_j + skin at its build (radii scaled by the
  // growth then); it is rebuilt when grains could have closed that margin: twice the largest
  // displacement since the build plus the pair's growth, 2 a_max (growth - growth at the build).
  constexpr double kSkin = 0.3;
  double a_max = 0;
  for (double a : grains.radius) a_max = std::max(a_max, a);
  std::vector<double> moved_x(n, 0.0), moved_y(n, 0.0);
  double growth = 0.5, growth_at_build = 0, max_moved2 = 0;
  bool built = false;
  for (int sweep = 0; sweep < 20000; ++sweep) {
    if (req.stop && req.stop()) throw RunStopped("stopped while packing the grains");
    for (std::size_t i = 0; i < n; ++i) scaled[i] = growth * grains.radius[i];
    if (!built || 2 * std::sqrt(max_moved2) + 2 * a_max * (growth - growth_at_build) > kSkin) {
      // positions relative to y_min for the neighbour search
      std::vector<double> yrel(grains.y);
      for (auto& v : yrel) v -= req.y_min;
      list.build(grains.x, yrel, scaled, box, kSkin);
      built = true, growth_at_build = growth, max_moved2 = 0;
      std::fill(moved_x.begin(), moved_x.end(), 0.0);
      std::fill(moved_y.begin(), moved_y.end(), 0.0);
    }
    std::fill(shift_x.begin(), shift_x.end(), 0.0);
    std::fill(shift_y.begin(), shift_y.end(), 0.0);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
        const std::uint32_t j = list.partner[k];
        double dx = grains.x[i] - grains.x[j], dy = grains.y[i] - grains.y[j];
        box.minimum_image(dx, dy);
        const double r = std::sqrt(dx * dx + dy * dy);
        const double overlap = scaled[i] + scaled[j] - r;
        if (overlap <= 0) continue;
        worst = std::max(worst, overlap);
        const double nx = r > 0 ? dx / r : 1.0, ny = r > 0 ? dy / r : 0.0;
        const double push = 0.5 * (overlap + 1e-4);
        shift_x[i] += push * nx, shift_y[i] += push * ny;
        shift_x[j] -= push * nx, shift_y[j] -= push * ny;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double y_before = grains.y[i];
      grains.x[i] += 0.6 * shift_x[i];
      grains.y[i] += 0.6 * shift_y[i];
      grains.x[i] -= req.length * std::floor(grains.x[i] / req.length);
      if (req.periodic_y) {
        grains.y[i] = req.y_min + std::fmod(std::fmod(grains.y[i] - req.y_min, req.height) + req.height, req.height);
      } else {
        const double a = scaled[i];
        grains.y[i] = std::clamp(grains.y[i], req.y_min + a, req.y_min + req.height - a);
      }
      // the displacement of this sweep (a periodic wrap is none; a clamp at a wall is)
      moved_x[i] += 0.6 * shift_x[i];
      moved_y[i] += req.periodic_y ? 0.6 * shift_y[i] : grains.y[i] - y_before;
      max_moved2 = std::max(max_moved2, moved_x[i] * moved_x[i] + moved_y[i] * moved_y[i]);
    }
    if (growth >= 1.0 && worst <= 0) return;
    if (worst < 1e-3) growth = std::min(1.0, growth + 0.02);
  }
  std::ostringstream o;
  o << "no loose packing without overlaps at box.packing_fraction = " << req.packing_fraction << " in a box of "
    << req.length << " x " << req.height << " d (box.length x box.height): lower box.packing_fraction (0.8 packs "
    << "in boxes of 12 d and more) or enlarge the box";
  throw InputError(o.str());
}

}  // namespace nlgran::dem

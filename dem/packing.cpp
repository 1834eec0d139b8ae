#include "dem/packing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace nlgran::dem {

namespace {

/// std::fmod(std::fmod(v, h) + h, h) for h > 0, bit for bit, without calling fmod when v is
/// within (-h, 2h) (a sweep moves a grain by a fraction of a diameter; the calls took a seventh of
/// the packing's time). fmod is exact: for v in [h, 2h) it is v - h, which the subtraction gives
/// exactly (Sterbenz), and v itself in (-h, h); the same holds for the sum s = r + h in (0, 2h].
double wrap_into_period(double v, double h) {
  const double r = (v > -h && v < h) ? v : (v >= h && v < 2 * h) ? v - h : std::fmod(v, h);
  const double s = r + h;
  return s < h ? s : s < 2 * h ? s - h : std::fmod(s, h);
}

/// Place the grains of `diameters` at random in the region, numbered in row-major order of 2 d
/// cells so that neighbours are near in memory (the sweeps, and the engine until its first sort by
/// cell, run over the pairs in index order).
void place_at_random(const PackingRequest& req, const std::vector<double>& diameters, std::mt19937_64& rng,
                     Grains& grains) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t n = diameters.size();
  std::vector<double> x0(n), y0(n);
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = req.length * unit(rng);
    y0[i] = req.y_min + req.height * unit(rng);
  }
  const auto columns = std::size_t(std::max(1.0, std::floor(req.length / 2.0)));
  const auto rows = std::size_t(std::max(1.0, std::floor(req.height / 2.0)));
  std::vector<std::size_t> cell(n), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(columns - 1, std::size_t(x0[i] / req.length * double(columns)));
    const auto cy = std::min(rows - 1, std::size_t((y0[i] - req.y_min) / req.height * double(rows)));
    cell[i] = cy * columns + cx, order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cell[a] < cell[b]; });
  grains.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    grains.set_diameter(k, diameters[order[k]]);
    grains.x[k] = x0[order[k]];
    grains.y[k] = y0[order[k]];
  }
}

/// Grow the placed grains from half size to full size while pushing overlapping pairs apart;
/// false when the grains jam first (no progress in kStuckSweeps sweeps, or 20000 sweeps).
bool grow_without_overlaps(const PackingRequest& req, Grains& grains) {
  const std::size_t n = grains.size();
  const BoxImages box{req.length, req.height, req.periodic_y, 0.0};
  GrainArray<double> scaled(n), shift_x(n), shift_y(n);
  NeighborList list;
  // The list holds every pair closer than a_i + a_j + skin at its build (radii scaled by the
  // growth then); it is rebuilt when grains could have closed that margin: twice the largest
  // displacement since the build plus the pair's growth, 2 a_max (growth - growth at the build).
  // No result depends on the skin (a sweep takes the overlapping pairs in the same order from any
  // list that holds them all). 57.8k grains packed fastest at 0.65 d (4.06-4.11 s; 0.8: 4.17-4.22
  // s, 1.0: 4.57 s; before this file's other two speed-ups, 0.3: 7.7 s, 0.5: 5.85 s, 0.65: 5.5 s); less
  // where the box is shorter than three cells of 2 a_max + 0.65 (the list needs three across; the
  // scene check lets a box be as short as three cells of the engine's skin).
  constexpr double kSkin = 0.65;
  // Each sweep moves every grain by kRelaxation times the sum of its pairs' half overlaps (over-
  // relaxed Jacobi); the grains grow by 2% once no overlap exceeds kGrowthGate. Measured (4 seeds
  // each): (0.6, 1e-3), the earlier values, packed none of the 30 x 30 d boxes at 0.83 within the
  // 20000 sweeps, nor walled 40 x 20 d at 0.82; (1.6, 1e-2) packed all of them, and 80 x 80 d at
  // 0.80 in 0.92 s. Neither packs 30 x 30 d at 0.84; 1.8 packed half of those but is nearer the
  // relaxation's instability (2 for an isolated pair).
  constexpr double kRelaxation = 1.6, kGrowthGate = 1e-2;
  // A jammed placement: neither growth nor a halving of the largest overlap in this many sweeps
  // (with the earlier relaxation 0.6, 3.6k grains at full size halved it every ~550 sweeps).
  constexpr int kStuckSweeps = 4000;
  double a_max = 0;
  for (double a : grains.radius) a_max = std::max(a_max, a);
  const double across = req.periodic_y ? std::min(req.length, req.height) : req.length;
  const double skin = std::min(kSkin, across / 3 * (1 - 1e-9) - 2 * a_max);
  if (!(skin > 0))  // the scene check keeps boxes longer than three cells of 2 a_max + the engine's skin
    throw std::invalid_argument("packing: the box is shorter than three grain diameters (" + std::to_string(across) +
                                " d)");
  std::vector<double> moved_x(n, 0.0), moved_y(n, 0.0);
  double growth = 0.5, growth_at_build = 0, max_moved2 = 0;
  double worst_at_progress = std::numeric_limits<double>::infinity();
  int progress_sweep = 0;
  bool built = false;
  for (int sweep = 0; sweep < 20000; ++sweep) {
    if (req.stop && req.stop()) throw RunStopped("stopped while packing the grains");
    for (std::size_t i = 0; i < n; ++i) scaled[i] = growth * grains.radius[i];
    if (!built || 2 * std::sqrt(max_moved2) + 2 * a_max * (growth - growth_at_build) > skin) {
      // positions relative to y_min for the neighbour search
      GrainArray<double> yrel(grains.y);
      for (auto& v : yrel) v -= req.y_min;
      list.build(grains.x, yrel, scaled, box, skin);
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
        const double r2 = dx * dx + dy * dy, reach = scaled[i] + scaled[j];
        // most listed pairs are apart by far more than the roundings: no square root for them
        if (r2 > reach * reach * (1 + 1e-9)) continue;
        const double r = std::sqrt(r2);
        const double overlap = reach - r;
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
      grains.x[i] += kRelaxation * shift_x[i];
      grains.y[i] += kRelaxation * shift_y[i];
      grains.x[i] -= req.length * std::floor(grains.x[i] / req.length);
      if (req.periodic_y) {
        grains.y[i] = req.y_min + wrap_into_period(grains.y[i] - req.y_min, req.height);
      } else {
        const double a = scaled[i];
        grains.y[i] = std::clamp(grains.y[i], req.y_min + a, req.y_min + req.height - a);
      }
      // the displacement of this sweep (a periodic wrap is none; a clamp at a wall is)
      // (the products are written out twice on purpose: sharing one changed the golden runs' last
      // bits, the compiler fusing each product into its sum)
      moved_x[i] += kRelaxation * shift_x[i];
      moved_y[i] += req.periodic_y ? kRelaxation * shift_y[i] : grains.y[i] - y_before;
      max_moved2 = std::max(max_moved2, moved_x[i] * moved_x[i] + moved_y[i] * moved_y[i]);
    }
    if (growth >= 1.0 && worst <= 0) return true;
    if (worst < kGrowthGate && growth < 1.0) {
      growth = std::min(1.0, growth + 0.02);
      worst_at_progress = std::numeric_limits<double>::infinity(), progress_sweep = sweep;
    } else if (worst < 0.5 * worst_at_progress) {
      worst_at_progress = worst, progress_sweep = sweep;
    } else if (sweep - progress_sweep > kStuckSweeps) {
      return false;
    }
  }
  return false;
}

}  // namespace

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
  // A placement that jams is drawn again: in walled boxes of 10 x 8 d at 0.80, 3 in 10 placements
  // jam (measured, 10 seeds), so five attempts fail about once in 400.
  constexpr int kAttempts = 5;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    place_at_random(req, diameters, rng, grains);
    if (grow_without_overlaps(req, grains)) return;
  }
  std::ostringstream o;
  o << "no loose packing without overlaps at box.packing_fraction = " << req.packing_fraction << " in a box of "
    << req.length << " x " << req.height << " d (box.length x box.height): lower box.packing_fraction (0.8 packs "
    << "in boxes of 12 d and more) or enlarge the box";
  throw InputError(o.str());
}

}  // namespace nlgran::dem

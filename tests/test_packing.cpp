// The loose packing (dem/packing.cpp) and the neighbour list's search (dem/neighbor_list.cpp),
// against brute force: the packing leaves no overlap, also in the shortest boxes a scene may have;
// the list holds exactly the pairs closer than a_i + a_j + skin, whatever the grains' order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/units.h"
#include "dem/packing.h"

using namespace nlgran;

namespace {
/// The largest overlap of any pair (minimum image; 0 if none).
double largest_overlap(const dem::PackingRequest& req, const dem::Grains& g) {
  const dem::BoxImages box{req.length, req.height, req.periodic_y, 0.0};
  double worst = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      double dx = g.x[i] - g.x[j], dy = g.y[i] - g.y[j];
      box.minimum_image(dx, dy);
      worst = std::max(worst, g.radius[i] + g.radius[j] - std::sqrt(dx * dx + dy * dy));
    }
  return worst;
}

/// Is every grain inside the region (periodic: its centre in the box; walled: a from y_min and
/// from y_min + H)?
bool all_inside(const dem::PackingRequest& req, const dem::Grains& g) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double lo = req.periodic_y ? req.y_min : req.y_min + g.radius[i] - 1e-12;
    const double hi = req.periodic_y ? req.y_min + req.height : req.y_min + req.height - g.radius[i] + 1e-12;
    if (!(g.x[i] >= 0 && g.x[i] < req.length && g.y[i] >= lo && (req.periodic_y ? g.y[i] < hi : g.y[i] <= hi)))
      return false;
  }
  return true;
}
}  // namespace

TEST_CASE("a loose packing leaves no overlap, also in the shortest boxes a scene may have", "[dem][packing]") {
  struct Case {
    double length, height, fraction, polydispersity;
    bool periodic;
  };
  // 5 d is the least box.length a scene may have; at polydispersity 0.5 the scene check asks for
  // 5.25 d (three cells of 2 a_max + 0.25). In neither does the packing's own list skin fit three
  // cells across (5.55 and 6.45 d), so the packing cuts it down
  for (const Case c : {Case{5, 5, 0.6, 0.2, true}, Case{5, 8, 0.6, 0.2, false}, Case{5.3, 5.3, 0.6, 0.5, true},
                       Case{30, 30, 0.8, 0.2, true}, Case{40, 20, 0.8, 0.2, false}}) {
    for (std::uint64_t seed : {1, 2}) {
      dem::PackingRequest req;
      req.length = c.length, req.height = c.height, req.packing_fraction = c.fraction, req.periodic_y = c.periodic;
      req.polydispersity = c.polydispersity;
      req.y_min = c.periodic ? 0.0 : 1.5;
      std::mt19937_64 rng(seed);
      dem::Grains g;
      dem::generate_loose_packing(req, rng, g);
      double area = 0;
      for (double a : g.radius) area += units::disk_area(2 * a);
      INFO("box " << c.length << " x " << c.height << (c.periodic ? " periodic" : " walled") << ", seed " << seed);
      CHECK(area >= c.fraction * c.length * c.height);
      CHECK(largest_overlap(req, g) <= 0);
      CHECK(all_inside(req, g));
    }
  }
}

TEST_CASE("the list holds exactly the pairs closer than a_i + a_j + skin, each in its lower grain's row", "[dem][list]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Case {
    bool periodic;
    double shift;  ///< Lees-Edwards x shift of the image above
  };
  for (const Case c : {Case{true, 0.0}, Case{true, 7.3}, Case{false, 0.0}}) {
    const double L = 20, H = 15, skin = 0.25;
    const std::size_t n = 400, immobile = c.periodic ? n : n - 40;  // walled: the last 40 immobile
    dem::GrainArray<double> x(n), y(n), r(n);
    for (std::size_t i = 0; i < n; ++i)  // random positions in random order: grains of a cell far apart in index
      x[i] = L * unit(rng), y[i] = H * unit(rng), r[i] = 0.4 + 0.2 * unit(rng);
    const dem::BoxImages box{L, H, c.periodic, c.shift};
    dem::NeighborList list;
    list.immobile_begin = immobile;
    list.build(x, y, r, box, skin);
    std::size_t wrong_rows = 0, pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::uint32_t> expected;
      for (std::size_t j = i + 1; j < n; ++j) {
        if (i >= immobile && j >= immobile) continue;
        double dx = x[i] - x[j], dy = y[i] - y[j];
        box.minimum_image(dx, dy);
        const double reach = r[i] + r[j] + skin;
        if (dx * dx + dy * dy < reach * reach) expected.push_back(std::uint32_t(j));
      }
      pairs += expected.size();
      const std::vector<std::uint32_t> listed(list.partner.begin() + list.row_start[i],
                                              list.partner.begin() + list.row_start[i + 1]);
      wrong_rows += listed != expected;
    }
    INFO((c.periodic ? "periodic" : "walled") << ", shift " << c.shift);
    CHECK(wrong_rows == 0);
    CHECK(list.pairs() == pairs);
    CHECK(pairs > 2 * n);  // a dense set: rows have candidates in most of their nine cells
  }
}

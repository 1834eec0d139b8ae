// The Verlet list's rebuild criterion (dem/engine.h): at every step every touching pair is listed,
// in a stream past fixed obstacles (the walled flows' case, where the displacements since the
// build spread from 0 to U t) and in a sheared Lees-Edwards gas.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "dem/periodic_x_box.h"
#include "engine_fixture.h"

using namespace nlgran;

namespace {
/// Pairs that touch (centre distance below the sum of the radii, minimum image) but are not listed.
template <class E>
int unlisted_touching_pairs(const E& e) {
  const dem::Grains& g = e.grains;
  const dem::NeighborList& l = e.list;
  int missing = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      if (i >= e.mobile() && j >= e.mobile()) continue;  // two immobile grains are never listed
      double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i], dvx = 0;
      e.box.minimum_image(dx, dy, dvx);
      const double contact = g.radius[i] + g.radius[j];
      if (dx * dx + dy * dy >= contact * contact) continue;
      const auto first = l.partner.begin() + l.row_start[i], last = l.partner.begin() + l.row_start[i + 1];
      if (!std::binary_search(first, last, std::uint32_t(j))) ++missing;
    }
  return missing;
}
}  // namespace

TEST_CASE("every touching pair is listed at every step, in a stream past fixed obstacles and in a sheared gas",
          "[contact][list]") {
  const GrainParams material;  // the scene's defaults
  // a stream at U = 2 past immobile grains (walled flows: no streaming field), on 1 or 2 threads
  auto stream = [&](int threads) {
    auto init = test::random_gas(3, 30, 0.7, 0.3, true);
    for (auto& g : init) g.vx += 2.0;
    const std::size_t obstacles = init.size() / 10;  // the last tenth stays where it is
    auto e = test::make_engine_in(dem::PeriodicXBox{30, 30, 0}, init, material, 0.02, threads,
                                  init.size() - obstacles);
    int missing = 0, touching_steps = 0;
    for (int k = 0; k < 3000; ++k) {
      e.step();
      missing += unlisted_touching_pairs(e);
      touching_steps += e.contacts > 0;
    }
    CHECK(missing == 0);
    CHECK(touching_steps > 2500);
    CHECK(e.rebuilds > 20);  // the list was rebuilt often: the criterion decided many times
  };
  SECTION("a stream past immobile grains, one thread") { stream(1); }
  SECTION("a stream past immobile grains, two threads (each thread's spread merged)") { stream(2); }
  SECTION("a sheared Lees-Edwards gas (plane shear: displacements against the streaming field)") {
    auto e = test::make_engine(test::random_gas(5, 30, 0.7, 0.3, true), material, 0.02, 30);
    e.box.shear_velocity = 3.0;  // shear rate 0.1
    int missing = 0;
    for (int k = 0; k < 3000; ++k) {
      e.step();
      missing += unlisted_touching_pairs(e);
    }
    CHECK(missing == 0);
    CHECK(e.rebuilds > 20);
  }
}

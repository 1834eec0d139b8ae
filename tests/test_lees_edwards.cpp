// Lees-Edwards images: a contact across the boundary sees the right relative velocity and keeps
// its tangential history while one of its grains crosses.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "dem/periodic_x_box.h"
#include "engine_fixture.h"

using nlgran::GrainParams;
using nlgran::test::GrainInit;
using nlgran::test::make_engine;

TEST_CASE("minimum image across the sheared boundary shifts position and velocity", "[lees-edwards]") {
  nlgran::dem::LeesEdwardsBox box{20, 10, 3.0, 0.7};
  // i near the top, j near the bottom: j's image above is at x_j + 3, y_j + 10, moving at +0.7
  double dx = 5.0 - 2.5, dy = 9.8 - 0.3, dvx = 0.1 - (-0.2);
  box.minimum_image(dx, dy, dvx);
  CHECK(dx == Approx(5.0 - (2.5 + 3.0)));
  CHECK(dy == Approx(9.8 - (0.3 + 10.0)));
  CHECK(dvx == Approx(0.1 - (-0.2 + 0.7)));
  // wrap: leaving through the top re-enters at the bottom shifted back
  double x = 4.0, y = 10.05, vx = 0.5;
  CHECK(box.wrap(x, y, vx) == 1);
  CHECK(x == Approx(1.0));
  CHECK(y == Approx(0.05));
  CHECK(vx == Approx(-0.2));
}

TEST_CASE("the wraps put a grain back into the cell either way and leave one inside untouched", "[lees-edwards]") {
  const nlgran::dem::LeesEdwardsBox box{20, 10, 3.0, 0.7};
  {  // out through the bottom: enters at the top, shifted forward by the offset, and past x = L
    double x = 18.5, y = -0.25, vx = 0.1;
    CHECK(box.wrap(x, y, vx) == -1);
    CHECK(x == Approx(18.5 + 3.0 - 20));
    CHECK(y == Approx(9.75));
    CHECK(vx == Approx(0.8));
  }
  {  // out through the top and below x = 0 after the shift back
    double x = 1.0, y = 10.0, vx = 0.0;
    CHECK(box.wrap(x, y, vx) == 1);
    CHECK(x == Approx(1.0 - 3.0 + 20));
    CHECK(y == Approx(0.0).margin(1e-15));
    CHECK(vx == Approx(-0.7));
  }
  {  // inside, and on the lower edges: not a bit changes (y = 0 and x = 0 are in the cell)
    for (const auto& p : {std::array<double, 3>{7.25, 3.5, -0.3}, std::array<double, 3>{0.0, 0.0, 0.2},
                          std::array<double, 3>{std::nextafter(20.0, 0.0), std::nextafter(10.0, 0.0), 0.0}}) {
      double x = p[0], y = p[1], vx = p[2];
      CHECK(box.wrap(x, y, vx) == 0);
      CHECK(x == p[0]);
      CHECK(y == p[1]);
      CHECK(vx == p[2]);
    }
  }
  {  // x only, either side, for the walled flows' box (y open)
    const nlgran::dem::PeriodicXBox walls{20, 10, 0.5};
    double x = -0.5, y = -3.0, vx = 1.0;
    CHECK(walls.wrap(x, y, vx) == 0);
    CHECK(x == Approx(19.5));
    CHECK(y == -3.0);
    x = 41.0;
    walls.wrap(x, y, vx);
    CHECK(x == Approx(1.0));
    x = 19.75;
    walls.wrap(x, y, vx);
    CHECK(x == 19.75);
  }
}

TEST_CASE("a contact keeps its history while a grain crosses the Lees-Edwards boundary",
          "[lees-edwards]") {
  GrainParams m;
  m.restitution = 0.5;
  m.friction = 0.5;
  const double H = 20, L = 20, offset = 3.0, V = 0.5;
  // A near the top moving up (it crosses y = H within a few steps); B near the bottom, whose
  // image above touches A. The same pair placed mid-box, with B given its image's velocity,
  // must feel the same forces step by step.
  const GrainInit a_cross{5.0, H - 0.002, 0.1, 1.0, 0.2, 1.0};
  const GrainInit b_cross{5.3 - offset, 0.87, -0.2 - V, 0.8, -0.1, 0.9};
  auto crossing = make_engine({a_cross, b_cross}, m, 0.02, L);
  crossing.box = nlgran::dem::LeesEdwardsBox{L, H, offset, V};
  crossing.initialise();
  const GrainInit a_mid{5.0, 9.998, 0.1, 1.0, 0.2, 1.0};
  const GrainInit b_mid{5.3, 10.87, -0.2, 0.8, -0.1, 0.9};
  auto middle = make_engine({a_mid, b_mid}, m, 0.02, L);
  REQUIRE(crossing.contacts == 1);
  REQUIRE(middle.contacts == 1);

  bool crossed_in_contact = false, had_history = false;
  for (int s = 0; s < 400; ++s) {
    crossing.step();
    middle.step();
    if (crossing.contacts == 0) break;
    if (crossing.grains.image_y[0] != 0) crossed_in_contact = true;
    had_history = had_history || crossing.list.tangential_displacement[0] != 0.0;
    INFO("step " << s);
    REQUIRE(crossing.grains.fx[0] == Approx(middle.grains.fx[0]).margin(1e-9));
    REQUIRE(crossing.grains.fy[0] == Approx(middle.grains.fy[0]).margin(1e-9));
    REQUIRE(crossing.grains.torque[0] == Approx(middle.grains.torque[0]).margin(1e-9));
    REQUIRE(crossing.list.tangential_displacement[0] ==
            Approx(middle.list.tangential_displacement[0]).margin(1e-12));
  }
  CHECK(crossed_in_contact);
  CHECK(had_history);
}

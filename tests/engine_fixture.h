#pragma once
// Small engines for the tests: a few grains in a large Lees-Edwards box (zero shear unless set).
#include <vector>

#include "core/scene.h"
#include "dem/engine.h"
#include "dem/lees_edwards.h"

namespace nlgran::test {

struct GrainInit {
  double x, y, vx, vy, omega, diameter;
};

inline dem::Engine<dem::LeesEdwardsBox> make_engine(const std::vector<GrainInit>& grains,
                                                    const GrainParams& material, double dt_fraction,
                                                    double box = 40, int threads = 1) {
  dem::Engine<dem::LeesEdwardsBox> e(threads);
  e.law = dem::ContactLaw::from_material(material);
  e.dt = dt_fraction * dem::mean_collision_time(e.law.normal_stiffness, e.law.damping_ratio);
  e.box = dem::LeesEdwardsBox{box, box, 0, 0};
  e.sort_every_rebuilds = 0;  // keep grain indices fixed for the checks
  e.grains.resize(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const auto& g = grains[i];
    e.grains.set_diameter(i, g.diameter);
    e.grains.x[i] = g.x, e.grains.y[i] = g.y;
    e.grains.vx[i] = g.vx, e.grains.vy[i] = g.vy, e.grains.omega[i] = g.omega;
  }
  e.initialise();
  return e;
}

}  // namespace nlgran::test

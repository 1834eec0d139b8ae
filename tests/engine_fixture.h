#pragma once
// Small engines for the tests: a few grains in a large Lees-Edwards box (zero shear unless set),
// or in any boundary with immobile grains (make_engine_in).
#include <cstdint>
#include <random>
#include <vector>

#include "core/scene.h"
#include "dem/engine.h"
#include "dem/lees_edwards.h"
#include "dem/packing.h"

namespace nlgran::test {

struct GrainInit {
  double x, y, vx, vy, omega, diameter;
};

/// An engine of `grains` in `box`; the grains from `mobile_count` on are immobile (inverse mass
/// and inertia 0, at rest: the rough walls' grains), after the mobile ones.
template <class Boundary>
dem::Engine<Boundary> make_engine_in(const Boundary& box, const std::vector<GrainInit>& grains,
                                     const GrainParams& material, double dt_fraction, int threads = 1,
                                     std::size_t mobile_count = SIZE_MAX) {
  dem::Engine<Boundary> e(threads);
  e.law = dem::contact_law(material);
  e.dt = dt_fraction * dem::collision_time(e.law);
  e.box = box;
  e.sort_every_rebuilds = 0;  // keep grain indices fixed for the checks
  e.mobile_count = mobile_count;
  e.grains.resize(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const auto& g = grains[i];
    const bool mobile = i < mobile_count;
    e.grains.set_diameter(i, g.diameter);
    e.grains.x[i] = g.x, e.grains.y[i] = g.y;
    e.grains.vx[i] = mobile ? g.vx : 0.0, e.grains.vy[i] = mobile ? g.vy : 0.0;
    e.grains.omega[i] = mobile ? g.omega : 0.0;
    if (!mobile) e.grains.inv_mass[i] = 0, e.grains.inv_inertia[i] = 0;
  }
  e.initialise();
  return e;
}

/// Grains in a large Lees-Edwards box of side `box` (zero shear), all mobile.
inline dem::Engine<dem::LeesEdwardsBox> make_engine(const std::vector<GrainInit>& grains,
                                                    const GrainParams& material, double dt_fraction,
                                                    double box = 40, int threads = 1) {
  return make_engine_in(dem::LeesEdwardsBox{box, box, 0, 0}, grains, material, dt_fraction, threads);
}

/// A loose random packing of the paper's polydispersity in a periodic box of side `side`, with
/// Gaussian velocities of standard deviation `speed` (and spins, when `spin`).
inline std::vector<GrainInit> random_gas(std::uint64_t seed, double side, double packing_fraction,
                                         double speed, bool spin) {
  std::mt19937_64 rng(seed);
  dem::Grains g;
  dem::PackingRequest req;
  req.length = req.height = side;
  req.packing_fraction = packing_fraction;
  dem::generate_loose_packing(req, rng, g);
  std::normal_distribution<double> normal(0, speed);
  std::vector<GrainInit> init;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double vx = normal(rng), vy = normal(rng);
    init.push_back({g.x[i], g.y[i], vx, vy, spin ? normal(rng) : 0.0, 2 * g.radius[i]});
  }
  return init;
}

}  // namespace nlgran::test

// Steady non-local granular fluidity (continuum/fluidity_steady.h): A^2 d^2 g'' = |mu - mu_s| (g - g_loc),
// shear rate = mu g. Walls: model.wall_bc.
#include <cmath>
#include <utility>

#include "continuum/model.h"

namespace nlgran::continuum {

void take_fluidity(const ModelContext& c, FluidityResult&& r, ModelPrediction& out) {
  out.fluidity = std::move(r.fluidity);
  take_solver_stats(r, out);
  for (std::size_t i = 0; i < c.grid.nodes(); ++i) {
    out.shear_rate[i] = c.stress.mu[i] * out.fluidity[i];
    out.inertial_number[i] = out.shear_rate[i] / std::sqrt(c.stress.pressure[i]);
  }
}

namespace {
void solve_ngf(const ModelContext& c, ModelPrediction& out) {
  take_fluidity(c, solve_steady_fluidity(c.grid, c.stress, fluidity_params(c.params), wall_conditions(c.params)), out);
}
}  // namespace

extern const ModelSpec kNgfModel{"ngf",      "A^2 d^2 g'' = |mu - mu_s| (g - g_loc), shear rate = mu g",
                                 {"A", "wall_bc"}, "A", 0.02, 5.0, solve_ngf};

}  // namespace nlgran::continuum

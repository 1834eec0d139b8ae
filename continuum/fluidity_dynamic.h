#pragma once
// Dynamic non-local granular fluidity (Henann & Kamrin, PNAS 110, 6730, 2013; DESIGN 1.4):
//   t0 dg/dt = A^2 d^2 g'' - (mu_s - mu) g - b sqrt(rho d^2 / P) mu g^2 ,
// on the grid nodes with the vertex-centred finite volumes of fluidity_steady.h. Its steady
// states: above yield and uniform, g = g_loc; below yield, for g << sqrt(P)(mu_s - mu)/(b mu),
// the steady ngf equation. g = 0 is always a steady state (unstable where the flow can sustain
// itself), so the steady solve starts from a nonzero g.
//   integrate_dynamic_fluidity: CVODE, BDF with a banded (tridiagonal) Jacobian, g >= 0 enforced
//     by constraints; runs until the residual is small (steady) or to a given time, and can record
//     the transient.
//   solve_dynamic_steady: KINSOL Newton with line search and the same banded Jacobian, from a
//     nonzero start (the steady-ngf solution by default); if Newton fails it marches with CVODE
//     towards the steady state and polishes with Newton.
// The residual reported is max_i |t0 dg_i/dt| / (g_max r_max), r_max the largest rate
// |mu_s - mu| + b mu g / sqrt(P) + A^2 / H^2 (dimensionless, scale-free in P).
#include <vector>

#include "continuum/fluidity_steady.h"

namespace nlgran::continuum {

struct DynamicOptions {
  double steady_tolerance = 1e-7;  ///< residual (as above) at which a march counts as steady
  double relative_tolerance = 1e-7;
  double max_time = 1e12;                ///< in units of t0
  std::vector<double> output_times;      ///< record g at these times (t0 units), increasing
  long max_steps = 200000;
};

struct FluidityTransient {
  std::vector<double> t;         ///< t0 units
  std::vector<double> fluidity;  ///< [k * nodes + i]
};

/// March from g_start. If `until_steady`, stop at the steady state (or max_time); otherwise
/// stop at the last output time.
FluidityResult integrate_dynamic_fluidity(const Grid& grid, const StressProfile& stress,
                                          const FluidityParams& params, const WallConditions& walls,
                                          const std::vector<double>& g_start, const DynamicOptions& options,
                                          bool until_steady, FluidityTransient* transient = nullptr);

/// The steady state by Newton from g_start (empty: the steady-ngf solution).
FluidityResult solve_dynamic_steady(const Grid& grid, const StressProfile& stress, const FluidityParams& params,
                                    const WallConditions& walls, std::vector<double> g_start = {},
                                    const DynamicOptions& options = {});

}  // namespace nlgran::continuum

#pragma once
// Dynamic non-local granular fluidity (Henann & Kamrin, PNAS 110, 6730, 2013; docs/reference.md,
// "Continuum models"):
//   t0 dg/dt = A^2 d^2 g'' - (mu_s - mu) g - b sqrt(rho d^2 / P) mu g^2 ,
// on the grid nodes with the vertex-centred finite volumes of fluidity_steady.h. Its steady
// states: above yield and uniform, g = g_loc; below yield, for g << sqrt(P)(mu_s - mu)/(b mu),
// the steady ngf equation. g = 0 is always a steady state (unstable where the flow can sustain
// itself), so the steady solve starts from a nonzero g.
// A reaction-diffusion problem for g (continuum/reaction_diffusion.h: diffusion A^2, reaction
// (mu_s - mu) g + b sqrt(rho d^2 / P) mu g^2), solved by its glue:
//   integrate_dynamic_fluidity: the CVODE march (until steady or to the last output time, with
//     the transient recorded);
//   solve_dynamic_steady: Newton from a nonzero start (the steady-ngf solution by default), else
//     a march towards the steady state and Newton.
// The residual reported is max_i |t0 dg_i/dt| / (g_max r_max), r_max the largest rate
// |mu_s - mu| + b mu g / sqrt(P) + A^2 / H^2 (dimensionless, scale-free in P).
#include <vector>

#include "continuum/fluidity_steady.h"
#include "continuum/reaction_diffusion.h"

namespace nlgran::continuum {

/// Times (max_time, output_times) in units of t0.
using DynamicOptions = ReactionDiffusionOptions;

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

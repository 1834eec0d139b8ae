#pragma once
// Steady non-local granular fluidity (Kamrin & Koval, PRL 108, 178301, 2012); docs/reference.md,
// "Continuum models":
//   xi^2 g'' = g - g_loc,  xi = A d / sqrt|mu - mu_s|,  g = shear rate / mu,
// solved in the singularity-free form
//   A^2 d^2 g'' = |mu - mu_s| (g - g_loc)
// (no division at mu = mu_s). With the stress given the problem is linear in g. Vertex-centred
// finite volumes on a possibly non-uniform grid (continuum/grid.h): for node i with control
// volume V_i and links h,
//   A^2 [ (g_{i+1} - g_i)/h_{i+1/2} - (g_i - g_{i-1})/h_{i-1/2} ] = V_i |mu_i - mu_s| (g_i - g_loc,i),
// zero flux through a Neumann wall. The matrix is a tridiagonal M-matrix solved directly without
// subtraction (continuum/m_matrix_tridiagonal.h): g >= 0 by construction, second order in h.
// Units: d = rho = 1, pressure in P_w, g in 1/t_i.
#include <string>
#include <vector>

#include "continuum/grid.h"
#include "continuum/local_law.h"
#include "continuum/m_matrix_tridiagonal.h"
#include "continuum/stress_profile.h"
#include "continuum/wall_condition.h"

namespace nlgran::continuum {

struct FluidityParams {
  LocalLaw local;
  double A = 0.8;   ///< non-local amplitude
  double t0 = 1.0;  ///< time scale of the dynamic model, t_i
};

struct FluidityResult {
  std::vector<double> fluidity;  ///< g on the grid nodes
  std::string status = "ok";    ///< "ok", or what went wrong / was degenerate
  bool converged = true;
  int steps = 0, newton_iterations = 0, jacobian_evaluations = 0, residual_evaluations = 0;
  double residual = 0;           ///< max-norm of the steady residual, scaled (see each solver)
};

/// The value of g a Dirichlet wall condition imposes, at the wall's mu and pressure (throws
/// std::logic_error for Neumann, which has none).
double wall_fluidity(const WallCondition& wall, const LocalLaw& law, double mu, double pressure);

/// Steady ngf on the stress profile sampled at the grid nodes (stress.size() == grid.nodes()).
/// A = 0 gives the local law exactly.
FluidityResult solve_steady_fluidity(const Grid& grid, const StressProfile& stress,
                                     const FluidityParams& params, const WallConditions& walls);

/// The same for repeated solves (root finding on a parameter): `out` and the solver's buffers
/// are reused, nothing is allocated after the first call of a size.
class SteadyFluiditySolver {
 public:
  void solve(const Grid& grid, const StressProfile& stress, const FluidityParams& params,
             const WallConditions& walls, FluidityResult& out);

 private:
  MMatrixTridiagonal system_;
  TridiagonalWorkspace workspace_;
};

}  // namespace nlgran::continuum

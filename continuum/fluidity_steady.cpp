#include "continuum/fluidity_steady.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace nlgran::continuum {

double wall_fluidity(const WallCondition& wall, const LocalLaw& law, double mu, double pressure) {
  switch (wall.kind) {
    case WallCondition::Kind::local: return law.fluidity(mu, pressure);
    case WallCondition::Kind::zero: return 0.0;
    case WallCondition::Kind::value: return wall.value;
    case WallCondition::Kind::neumann: break;
  }
  throw std::logic_error("wall_fluidity: a Neumann wall has no value");
}

FluidityResult solve_steady_fluidity(const Grid& grid, const StressProfile& stress,
                                     const FluidityParams& p, const WallConditions& walls) {
  FluidityResult out;
  SteadyFluiditySolver().solve(grid, stress, p, walls, out);
  return out;
}

void SteadyFluiditySolver::solve(const Grid& grid, const StressProfile& stress, const FluidityParams& p,
                                 const WallConditions& walls, FluidityResult& out) {
  const std::size_t n = grid.nodes();
  if (stress.size() != n) throw std::invalid_argument("stress profile and grid differ in size");
  out.status = "ok";
  out.converged = true;
  out.steps = 0;
  if (!(p.A >= 0) || !std::isfinite(p.A)) throw std::invalid_argument("A must be finite and >= 0");
  if (p.A == 0) {  // xi = 0: the local law exactly
    out.fluidity.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.fluidity[i] = p.local.fluidity(stress.mu[i], stress.pressure[i]);
    out.status = "ok (A = 0: local law)";
    return;
  }
  MMatrixTridiagonal& sys = system_;
  sys.conductance.resize(n - 1);
  sys.reaction.resize(n);
  sys.source.resize(n);
  const double a2 = p.A * p.A;
  for (std::size_t l = 0; l + 1 < n; ++l) sys.conductance[l] = a2 / grid.link(l);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = grid.control_volume(i);
    const double c = std::fabs(stress.mu[i] - p.local.mu_s);
    sys.reaction[i] = v * c;
    sys.source[i] = v * c * p.local.fluidity(stress.mu[i], stress.pressure[i]);
  }
  sys.first_value.reset();
  sys.last_value.reset();
  if (walls.bottom.is_dirichlet())
    sys.first_value = wall_fluidity(walls.bottom, p.local, stress.mu.front(), stress.pressure.front());
  if (walls.top.is_dirichlet())
    sys.last_value = wall_fluidity(walls.top, p.local, stress.mu.back(), stress.pressure.back());
  const TridiagonalSolveStatus st = solve_m_matrix_tridiagonal(sys, out.fluidity, workspace_);
  out.steps = 1;
  if (st.singular)
    out.status = "degenerate: mu = mu_s on a whole stretch with Neumann walls; g set to 0 there";
  // Residual of the discrete balance, relative to its largest term.
  double res = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double flux = 0;
    if (i > 0) flux -= sys.conductance[i - 1] * (out.fluidity[i] - out.fluidity[i - 1]);
    if (i + 1 < n) flux += sys.conductance[i] * (out.fluidity[i + 1] - out.fluidity[i]);
    const bool fixed = (i == 0 && sys.first_value) || (i + 1 == n && sys.last_value);
    if (fixed) continue;
    const double r = flux - sys.reaction[i] * out.fluidity[i] + sys.source[i];
    res = std::max(res, std::fabs(r));
    scale = std::max({scale, sys.reaction[i] * out.fluidity[i], sys.source[i],
                      (i > 0 ? sys.conductance[i - 1] : 0.0) * out.fluidity[i]});
  }
  out.residual = scale > 0 ? res / scale : res;
}

}  // namespace nlgran::continuum

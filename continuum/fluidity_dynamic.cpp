#include "continuum/fluidity_dynamic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "continuum/sundials_handles.h"

namespace nlgran::continuum {

namespace {

// The right-hand side in the time tau = t / t0:  dg/dtau = rate(g). Fixed (Dirichlet) nodes do not
// move. Everything a residual or Jacobian evaluation needs, precomputed.
struct DynamicProblem {
  std::size_t n = 0;
  std::vector<double> conductance;  // A^2 / h, per link
  std::vector<double> inv_volume;   // 1 / V_i
  std::vector<double> linear;       // mu_s - mu_i
  std::vector<double> quadratic;    // b mu_i / sqrt(P_i)
  std::vector<double> local_fluidity;  // g_loc,i
  std::vector<char> fixed;
  std::vector<double> fixed_value;
  double diffusion_rate = 0;        // A^2 / H^2

  DynamicProblem(const Grid& grid, const StressProfile& s, const FluidityParams& p, const WallConditions& w)
      : n(grid.nodes()) {
    if (s.size() != n) throw std::invalid_argument("stress profile and grid differ in size");
    conductance.resize(n - 1);
    for (std::size_t l = 0; l + 1 < n; ++l) conductance[l] = p.A * p.A / grid.link(l);
    inv_volume.resize(n);
    linear.resize(n);
    quadratic.resize(n);
    local_fluidity.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      local_fluidity[i] = p.local.fluidity(s.mu[i], s.pressure[i]);
      inv_volume[i] = 1.0 / grid.control_volume(i);
      linear[i] = p.local.mu_s - s.mu[i];
      quadratic[i] = p.local.secant_slope(s.mu[i]) * s.mu[i] / std::sqrt(s.pressure[i]);
    }
    fixed.assign(n, 0);
    fixed_value.assign(n, 0.0);
    if (w.bottom.is_dirichlet()) {
      fixed[0] = 1;
      fixed_value[0] = wall_fluidity(w.bottom, p.local, s.mu.front(), s.pressure.front());
    }
    if (w.top.is_dirichlet()) {
      fixed[n - 1] = 1;
      fixed_value[n - 1] = wall_fluidity(w.top, p.local, s.mu.back(), s.pressure.back());
    }
    const double h = grid.top() - grid.bottom();
    diffusion_rate = p.A * p.A / (h * h);
  }

  void rate(const double* g, double* r) const {
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed[i]) {
        r[i] = 0;
        continue;
      }
      double flux = 0;
      if (i > 0) flux += conductance[i - 1] * (g[i - 1] - g[i]);
      if (i + 1 < n) flux += conductance[i] * (g[i + 1] - g[i]);
      r[i] = inv_volume[i] * flux - linear[i] * g[i] - quadratic[i] * g[i] * g[i];
    }
  }

  /// d rate / d g into a band matrix (fixed rows: `fixed_diagonal` on the diagonal).
  void jacobian(const double* g, SUNMatrix J, double fixed_diagonal) const {
    SUNMatZero(J);
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = static_cast<sunindextype>(i);
      if (fixed[i]) {
        SM_ELEMENT_B(J, row, row) = fixed_diagonal;
        continue;
      }
      double diag = -linear[i] - 2 * quadratic[i] * g[i];
      if (i > 0) {
        diag -= inv_volume[i] * conductance[i - 1];
        SM_ELEMENT_B(J, row, row - 1) = inv_volume[i] * conductance[i - 1];
      }
      if (i + 1 < n) {
        diag -= inv_volume[i] * conductance[i];
        SM_ELEMENT_B(J, row, row + 1) = inv_volume[i] * conductance[i];
      }
      SM_ELEMENT_B(J, row, row) = diag;
    }
  }

  /// The largest rate in the problem at g (sets the residual scale).
  double rate_scale(const double* g) const {
    double r = diffusion_rate;
    for (std::size_t i = 0; i < n; ++i) r = std::max(r, std::fabs(linear[i]) + quadratic[i] * std::fabs(g[i]));
    return r;
  }

  /// max |rate| / (g_max r_max); 0 for g = 0.
  double residual(const double* g, std::vector<double>& work) const {
    work.resize(n);
    rate(g, work.data());
    double gmax = 0, rmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
      gmax = std::max(gmax, std::fabs(g[i]));
      if (!fixed[i]) rmax = std::max(rmax, std::fabs(work[i]));
    }
    return gmax > 0 ? rmax / (gmax * rate_scale(g)) : 0.0;
  }
};

int cvode_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  static_cast<const DynamicProblem*>(data)->rate(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}
int cvode_jacobian(sunrealtype, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  static_cast<const DynamicProblem*>(data)->jacobian(N_VGetArrayPointer(y), J, 0.0);
  return 0;
}
// KINSOL: F = rate on free nodes, g - value on fixed ones.
int kinsol_residual(N_Vector u, N_Vector f, void* data) {
  const auto* p = static_cast<const DynamicProblem*>(data);
  const double* g = N_VGetArrayPointer(u);
  double* r = N_VGetArrayPointer(f);
  p->rate(g, r);
  for (std::size_t i = 0; i < p->n; ++i)
    if (p->fixed[i]) r[i] = g[i] - p->fixed_value[i];
  return 0;
}
int kinsol_jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector) {
  static_cast<const DynamicProblem*>(data)->jacobian(N_VGetArrayPointer(u), J, 1.0);
  return 0;
}

sundials::Vector make_vector(const std::vector<double>& v, SUNContext ctx) {
  sundials::Vector out(N_VNew_Serial(static_cast<sunindextype>(v.size()), ctx));
  if (!out) throw std::runtime_error("N_VNew_Serial failed");
  std::copy(v.begin(), v.end(), N_VGetArrayPointer(out.get()));
  return out;
}

void check_start(const std::vector<double>& g, std::size_t n) {
  if (g.size() != n) throw std::invalid_argument("start fluidity and grid differ in size");
  for (double v : g)
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("start fluidity must be finite and >= 0");
}

}  // namespace

FluidityResult integrate_dynamic_fluidity(const Grid& grid, const StressProfile& stress, const FluidityParams& params,
                                          const WallConditions& walls, const std::vector<double>& g_start,
                                          const DynamicOptions& opt, bool until_steady, FluidityTransient* transient) {
  const DynamicProblem problem(grid, stress, params, walls);
  const std::size_t n = problem.n;
  check_start(g_start, n);
  std::vector<double> g0 = g_start;
  for (std::size_t i = 0; i < n; ++i)
    if (problem.fixed[i]) g0[i] = problem.fixed_value[i];
  const double g_ref = std::max(*std::max_element(g0.begin(), g0.end()), std::numeric_limits<double>::min());

  FluidityResult out;
  std::vector<double> work;
  if (*std::max_element(g0.begin(), g0.end()) == 0) {
    out.fluidity.assign(n, 0.0);
    out.status = "ok (g = 0 at the start and on the walls: g stays 0)";
    if (transient)
      for (double t : opt.output_times) {
        transient->t.push_back(t * params.t0);
        transient->fluidity.insert(transient->fluidity.end(), n, 0.0);
      }
    return out;
  }

  auto ctx = sundials::make_context();
  auto y = make_vector(g0, ctx.get());
  auto constraints = make_vector(std::vector<double>(n, 1.0), ctx.get());  // g >= 0
  sundials::Matrix J(SUNBandMatrix(static_cast<sunindextype>(n), 1, 1, ctx.get()));
  sundials::LinearSolver ls(SUNLinSol_Band(y.get(), J.get(), ctx.get()));
  sundials::CvodeMemory mem(CVodeCreate(CV_BDF, ctx.get()));
  if (!J || !ls || !mem) throw std::runtime_error("SUNDIALS allocation failed");
  sundials::check(CVodeInit(mem.get(), cvode_rhs, 0.0, y.get()), "CVodeInit");
  // failures come back as return flags (a status in the prediction), not as text on stderr
  sundials::check(CVodeSetErrHandlerFn(mem.get(), sundials::silent_cvode_error, nullptr), "CVodeSetErrHandlerFn");
  sundials::check(CVodeSStolerances(mem.get(), opt.relative_tolerance, 1e-14 * g_ref), "CVodeSStolerances");
  sundials::check(CVodeSetUserData(mem.get(), const_cast<DynamicProblem*>(&problem)), "CVodeSetUserData");
  sundials::check(CVodeSetLinearSolver(mem.get(), ls.get(), J.get()), "CVodeSetLinearSolver");
  sundials::check(CVodeSetJacFn(mem.get(), cvode_jacobian), "CVodeSetJacFn");
  sundials::check(CVodeSetMaxNumSteps(mem.get(), opt.max_steps), "CVodeSetMaxNumSteps");
  sundials::check(CVodeSetConstraints(mem.get(), constraints.get()), "CVodeSetConstraints");

  double t = 0;
  double* yp = N_VGetArrayPointer(y.get());
  int flag = 0;
  for (double tout : opt.output_times) {  // the transient, in t0 units
    if (tout <= t) continue;
    flag = CVode(mem.get(), tout, y.get(), &t, CV_NORMAL);
    if (flag < 0) break;
    if (transient) {
      transient->t.push_back(t * params.t0);
      transient->fluidity.insert(transient->fluidity.end(), yp, yp + n);
    }
  }
  out.status = "ok";
  if (flag >= 0 && until_steady) {
    CVodeSetStopTime(mem.get(), opt.max_time);
    out.converged = false;
    while (true) {
      flag = CVode(mem.get(), opt.max_time, y.get(), &t, CV_ONE_STEP);
      if (flag < 0) break;
      if (problem.residual(yp, work) <= opt.steady_tolerance) {
        out.converged = true;
        break;
      }
      if (*std::max_element(yp, yp + n) < 1e-12 * g_ref) {  // the flow has died out: g = 0
        std::fill(yp, yp + n, 0.0);
        out.converged = true;
        out.status = "ok (decayed to g = 0)";
        break;
      }
      if (flag == CV_TSTOP_RETURN || t >= opt.max_time) break;
    }
    if (flag >= 0 && !out.converged) out.status = "not steady by t = max_time";
  }
  if (flag < 0) {
    out.converged = false;
    out.status = std::string("CVODE failed: ") + CVodeGetReturnFlagName(flag);
  }
  long steps = 0, rhs = 0, jac = 0, newton = 0;
  CVodeGetNumSteps(mem.get(), &steps);
  CVodeGetNumRhsEvals(mem.get(), &rhs);
  CVodeGetNumJacEvals(mem.get(), &jac);
  CVodeGetNumNonlinSolvIters(mem.get(), &newton);
  out.steps = static_cast<int>(steps);
  out.residual_evaluations = static_cast<int>(rhs);
  out.jacobian_evaluations = static_cast<int>(jac);
  out.newton_iterations = static_cast<int>(newton);
  out.fluidity.assign(yp, yp + n);
  for (double& v : out.fluidity) v = std::max(v, 0.0);  // constraints allow -rounding
  out.residual = problem.residual(out.fluidity.data(), work);
  return out;
}

namespace {
FluidityResult newton_steady(const DynamicProblem& problem, const std::vector<double>& g_start,
                             const Grid& grid, const FluidityParams& params) {
  const std::size_t n = problem.n;
  FluidityResult out;
  auto ctx = sundials::make_context();
  auto u = make_vector(g_start, ctx.get());
  const double g_ref = *std::max_element(g_start.begin(), g_start.end());
  const double r_ref = problem.rate_scale(g_start.data());
  auto uscale = make_vector(std::vector<double>(n, 1.0 / g_ref), ctx.get());
  auto fscale = make_vector(std::vector<double>(n, 1.0 / (g_ref * r_ref)), ctx.get());
  auto constraints = make_vector(std::vector<double>(n, 1.0), ctx.get());
  sundials::Matrix J(SUNBandMatrix(static_cast<sunindextype>(n), 1, 1, ctx.get()));
  sundials::LinearSolver ls(SUNLinSol_Band(u.get(), J.get(), ctx.get()));
  sundials::KinsolMemory mem(KINCreate(ctx.get()));
  if (!J || !ls || !mem) throw std::runtime_error("SUNDIALS allocation failed");
  // Rounding floor of the discrete second derivative, relative to the residual scale.
  const double h = grid.smallest_link();
  const double floor = std::numeric_limits<double>::epsilon() * params.A * params.A / (h * h) / r_ref;
  const double ftol = std::max(1e-14, 10 * floor);
  sundials::check(KINInit(mem.get(), kinsol_residual, u.get()), "KINInit");
  sundials::check(KINSetErrHandlerFn(mem.get(), sundials::silent_kinsol_error, nullptr), "KINSetErrHandlerFn");
  sundials::check(KINSetInfoHandlerFn(mem.get(), sundials::silent_kinsol_info, nullptr), "KINSetInfoHandlerFn");
  sundials::check(KINSetUserData(mem.get(), const_cast<DynamicProblem*>(&problem)), "KINSetUserData");
  sundials::check(KINSetLinearSolver(mem.get(), ls.get(), J.get()), "KINSetLinearSolver");
  sundials::check(KINSetJacFn(mem.get(), kinsol_jacobian), "KINSetJacFn");
  sundials::check(KINSetConstraints(mem.get(), constraints.get()), "KINSetConstraints");
  sundials::check(KINSetFuncNormTol(mem.get(), ftol), "KINSetFuncNormTol");
  sundials::check(KINSetScaledStepTol(mem.get(), 1e-15), "KINSetScaledStepTol");
  sundials::check(KINSetMaxNewtonStep(mem.get(), 1e3 * std::sqrt(double(n))), "KINSetMaxNewtonStep");
  sundials::check(KINSetMaxSetupCalls(mem.get(), 1), "KINSetMaxSetupCalls");  // exact Newton
  sundials::check(KINSetNumMaxIters(mem.get(), 200), "KINSetNumMaxIters");
  const int flag = KINSol(mem.get(), u.get(), KIN_LINESEARCH, uscale.get(), fscale.get());
  long iters = 0, fevals = 0, jevals = 0;
  KINGetNumNonlinSolvIters(mem.get(), &iters);
  KINGetNumFuncEvals(mem.get(), &fevals);
  KINGetNumJacEvals(mem.get(), &jevals);
  out.newton_iterations = static_cast<int>(iters);
  out.residual_evaluations = static_cast<int>(fevals);
  out.jacobian_evaluations = static_cast<int>(jevals);
  const double* up = N_VGetArrayPointer(u.get());
  out.fluidity.assign(up, up + n);
  for (double& v : out.fluidity) v = std::max(v, 0.0);
  std::vector<double> work;
  out.residual = problem.residual(out.fluidity.data(), work);
  out.converged = flag >= 0;  // KIN_SUCCESS, KIN_INITIAL_GUESS_OK, KIN_STEP_LT_STPTOL
  out.status = flag >= 0 ? "ok" : std::string("KINSOL failed: ") + KINGetReturnFlagName(flag);
  if (flag == KIN_STEP_LT_STPTOL) out.converged = out.residual < 1e-6;
  return out;
}
}  // namespace

FluidityResult solve_dynamic_steady(const Grid& grid, const StressProfile& stress, const FluidityParams& params,
                                    const WallConditions& walls, std::vector<double> g_start,
                                    const DynamicOptions& opt) {
  const DynamicProblem problem(grid, stress, params, walls);
  const std::size_t n = problem.n;
  if (g_start.empty()) g_start = solve_steady_fluidity(grid, stress, params, walls).fluidity;
  check_start(g_start, n);
  for (std::size_t i = 0; i < n; ++i)
    if (problem.fixed[i]) g_start[i] = problem.fixed_value[i];
  if (*std::max_element(g_start.begin(), g_start.end()) == 0) {
    FluidityResult out;
    out.fluidity.assign(n, 0.0);
    out.status = "ok (no flow: g = 0 is the only steady state reachable from this start)";
    return out;
  }
  FluidityResult newton = newton_steady(problem, g_start, grid, params);
  // Newton can be drawn to the unstable steady state g = 0 (from a start below g_loc the
  // logistic reaction sends its first step past zero). The physical state carries fluidity where
  // the flow is above yield; one that has lost it is rejected and the march decides.
  double local_sum = 0, found_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    local_sum += problem.local_fluidity[i];
    if (problem.local_fluidity[i] > 0) found_sum += newton.fluidity[i];
  }
  if (newton.converged && local_sum > 0 && found_sum < 1e-2 * local_sum) {
    newton.converged = false;
    newton.status = "Newton fell onto g = 0";
  }
  if (newton.converged) {
    newton.status = "ok (Newton)";
    return newton;
  }
  // Newton from this start failed: march towards the steady state, then polish.
  FluidityResult march = integrate_dynamic_fluidity(grid, stress, params, walls, g_start, opt, true);
  if (*std::max_element(march.fluidity.begin(), march.fluidity.end()) == 0) return march;
  FluidityResult polish = newton_steady(problem, march.fluidity, grid, params);
  polish.steps = march.steps;
  polish.newton_iterations += march.newton_iterations + newton.newton_iterations;
  polish.residual_evaluations += march.residual_evaluations + newton.residual_evaluations;
  polish.jacobian_evaluations += march.jacobian_evaluations + newton.jacobian_evaluations;
  if (polish.converged) {
    polish.status = "ok (Newton failed from the start; CVODE march then Newton)";
    return polish;
  }
  march.status = "not converged: " + newton.status + "; march: " + march.status + "; polish: " + polish.status;
  march.converged = false;
  return march;
}

}  // namespace nlgran::continuum

#include "continuum/reaction_diffusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "continuum/sundials_handles.h"

namespace nlgran::continuum {

ReactionDiffusion::ReactionDiffusion(const Grid& grid, double diffusion) : n_(grid.nodes()) {
  conductance_.resize(n_ - 1);
  for (std::size_t l = 0; l + 1 < n_; ++l) conductance_[l] = diffusion / grid.link(l);
  inv_volume_.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) inv_volume_[i] = 1.0 / grid.control_volume(i);
  fixed_.assign(n_, 0);
  fixed_value_.assign(n_, 0.0);
  const double h = grid.top() - grid.bottom(), h_min = grid.smallest_link();
  diffusion_rate_ = diffusion / (h * h);
  laplacian_floor_ = std::numeric_limits<double>::epsilon() * diffusion / (h_min * h_min);
}

void ReactionDiffusion::rate(const double* u, double* r) const {
  for (std::size_t i = 0; i < n_; ++i) {
    if (fixed_[i]) {
      r[i] = 0;
      continue;
    }
    double flux = 0;
    if (i > 0) flux += conductance_[i - 1] * (u[i - 1] - u[i]);
    if (i + 1 < n_) flux += conductance_[i] * (u[i + 1] - u[i]);
    r[i] = rate_at(i, u[i], inv_volume_[i] * flux);
  }
}

void ReactionDiffusion::jacobian(const double* u, void* band_matrix, double fixed_diagonal) const {
  SUNMatrix J = static_cast<SUNMatrix>(band_matrix);
  SUNMatZero(J);
  for (std::size_t i = 0; i < n_; ++i) {
    const auto row = static_cast<sunindextype>(i);
    if (fixed_[i]) {
      SM_ELEMENT_B(J, row, row) = fixed_diagonal;
      continue;
    }
    double diag = -reaction_derivative(i, u[i]);
    if (i > 0) {
      diag -= inv_volume_[i] * conductance_[i - 1];
      SM_ELEMENT_B(J, row, row - 1) = inv_volume_[i] * conductance_[i - 1];
    }
    if (i + 1 < n_) {
      diag -= inv_volume_[i] * conductance_[i];
      SM_ELEMENT_B(J, row, row + 1) = inv_volume_[i] * conductance_[i];
    }
    SM_ELEMENT_B(J, row, row) = diag;
  }
}

double ReactionDiffusion::rate_scale(const double* u) const {
  double r = diffusion_rate_;
  for (std::size_t i = 0; i < n_; ++i) r = std::max(r, reaction_scale(i, u[i]));
  return r;
}

double ReactionDiffusion::residual(const double* u, std::vector<double>& work) const {
  work.resize(n_);
  rate(u, work.data());
  double umax = 0, rmax = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    umax = std::max(umax, std::fabs(u[i]));
    if (!fixed_[i]) rmax = std::max(rmax, std::fabs(work[i]));
  }
  return umax > 0 ? rmax / (umax * rate_scale(u)) : 0.0;
}

namespace {

int cvode_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  static_cast<const ReactionDiffusion*>(data)->rate(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}
int cvode_jacobian(sunrealtype, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  static_cast<const ReactionDiffusion*>(data)->jacobian(N_VGetArrayPointer(y), J, 0.0);
  return 0;
}
// KINSOL: F = rate on free nodes, u - value on fixed ones.
int kinsol_residual(N_Vector u, N_Vector f, void* data) {
  const auto* p = static_cast<const ReactionDiffusion*>(data);
  const double* v = N_VGetArrayPointer(u);
  double* r = N_VGetArrayPointer(f);
  p->rate(v, r);
  for (std::size_t i = 0; i < p->nodes(); ++i)
    if (p->fixed(i)) r[i] = v[i] - p->fixed_value(i);
  return 0;
}
int kinsol_jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector) {
  static_cast<const ReactionDiffusion*>(data)->jacobian(N_VGetArrayPointer(u), J, 1.0);
  return 0;
}

sundials::Vector make_vector(const std::vector<double>& v, SUNContext ctx) {
  sundials::Vector out(N_VNew_Serial(static_cast<sunindextype>(v.size()), ctx));
  if (!out) throw std::runtime_error("N_VNew_Serial failed");
  std::copy(v.begin(), v.end(), N_VGetArrayPointer(out.get()));
  return out;
}

void check_start(const std::vector<double>& u, std::size_t n) {
  if (u.size() != n) throw std::invalid_argument("start field and grid differ in size");
  for (double v : u)
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("start field must be finite and >= 0");
}

}  // namespace

FieldSolve march(const ReactionDiffusion& problem, const std::vector<double>& u_start,
                 const ReactionDiffusionOptions& opt, bool until_steady, FieldTransient* transient) {
  const std::size_t n = problem.nodes();
  check_start(u_start, n);
  std::vector<double> u0 = u_start;
  for (std::size_t i = 0; i < n; ++i)
    if (problem.fixed(i)) u0[i] = problem.fixed_value(i);
  const double u_ref = std::max(*std::max_element(u0.begin(), u0.end()), std::numeric_limits<double>::min());

  FieldSolve out;
  std::vector<double> work;
  if (*std::max_element(u0.begin(), u0.end()) == 0) {
    out.u.assign(n, 0.0);
    out.status = "ok (u = 0 at the start and on the walls: u stays 0)";
    if (transient)
      for (double t : opt.output_times) {
        transient->t.push_back(t);
        transient->u.insert(transient->u.end(), n, 0.0);
      }
    return out;
  }

  auto ctx = sundials::make_context();
  auto y = make_vector(u0, ctx.get());
  auto constraints = make_vector(std::vector<double>(n, 1.0), ctx.get());  // u >= 0
  sundials::Matrix J(SUNBandMatrix(static_cast<sunindextype>(n), 1, 1, ctx.get()));
  sundials::LinearSolver ls(SUNLinSol_Band(y.get(), J.get(), ctx.get()));
  sundials::CvodeMemory mem(CVodeCreate(CV_BDF, ctx.get()));
  if (!J || !ls || !mem) throw std::runtime_error("SUNDIALS allocation failed");
  sundials::check(CVodeInit(mem.get(), cvode_rhs, 0.0, y.get()), "CVodeInit");
  // failures come back as return flags (a status in the prediction), not as text on stderr
  sundials::check(CVodeSetErrHandlerFn(mem.get(), sundials::silent_cvode_error, nullptr), "CVodeSetErrHandlerFn");
  sundials::check(CVodeSStolerances(mem.get(), opt.relative_tolerance, 1e-14 * u_ref), "CVodeSStolerances");
  sundials::check(CVodeSetUserData(mem.get(), const_cast<ReactionDiffusion*>(&problem)), "CVodeSetUserData");
  sundials::check(CVodeSetLinearSolver(mem.get(), ls.get(), J.get()), "CVodeSetLinearSolver");
  sundials::check(CVodeSetJacFn(mem.get(), cvode_jacobian), "CVodeSetJacFn");
  sundials::check(CVodeSetMaxNumSteps(mem.get(), opt.max_steps), "CVodeSetMaxNumSteps");
  sundials::check(CVodeSetConstraints(mem.get(), constraints.get()), "CVodeSetConstraints");

  double t = 0;
  double* yp = N_VGetArrayPointer(y.get());
  int flag = 0;
  for (double tout : opt.output_times) {
    if (tout <= t) continue;
    flag = CVode(mem.get(), tout, y.get(), &t, CV_NORMAL);
    if (flag < 0) break;
    if (transient) {
      transient->t.push_back(t);
      transient->u.insert(transient->u.end(), yp, yp + n);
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
      if (*std::max_element(yp, yp + n) < 1e-12 * u_ref) {  // the flow has died out: u = 0
        std::fill(yp, yp + n, 0.0);
        out.converged = true;
        out.status = "ok (decayed to u = 0)";
        break;
      }
      if (flag == CV_TSTOP_RETURN || t >= opt.max_time) break;
    }
    if (flag >= 0 && !out.converged) out.status = "not steady by t = max_time";
  }
  if (flag < 0) {
    out.converged = false;
    out.status = std::string("CVODE failed: ") + sundials::flag_name(CVodeGetReturnFlagName(flag));
  }
  long steps = 0, rhs = 0, jac = 0, iterations = 0;
  CVodeGetNumSteps(mem.get(), &steps);
  CVodeGetNumRhsEvals(mem.get(), &rhs);
  CVodeGetNumJacEvals(mem.get(), &jac);
  CVodeGetNumNonlinSolvIters(mem.get(), &iterations);
  out.steps = static_cast<int>(steps);
  out.residual_evaluations = static_cast<int>(rhs);
  out.jacobian_evaluations = static_cast<int>(jac);
  out.newton_iterations = static_cast<int>(iterations);
  out.u.assign(yp, yp + n);
  for (double& v : out.u) v = std::max(v, 0.0);  // constraints allow -rounding
  out.residual = problem.residual(out.u.data(), work);
  return out;
}

FieldSolve newton(const ReactionDiffusion& problem, const std::vector<double>& u_start) {
  const std::size_t n = problem.nodes();
  check_start(u_start, n);
  FieldSolve out;
  auto ctx = sundials::make_context();
  auto u = make_vector(u_start, ctx.get());
  const double u_ref = *std::max_element(u_start.begin(), u_start.end());
  const double r_ref = problem.rate_scale(u_start.data());
  auto uscale = make_vector(std::vector<double>(n, 1.0 / u_ref), ctx.get());
  auto fscale = make_vector(std::vector<double>(n, 1.0 / (u_ref * r_ref)), ctx.get());
  auto constraints = make_vector(std::vector<double>(n, 1.0), ctx.get());
  sundials::Matrix J(SUNBandMatrix(static_cast<sunindextype>(n), 1, 1, ctx.get()));
  sundials::LinearSolver ls(SUNLinSol_Band(u.get(), J.get(), ctx.get()));
  sundials::KinsolMemory mem(KINCreate(ctx.get()));
  if (!J || !ls || !mem) throw std::runtime_error("SUNDIALS allocation failed");
  // the rounding floor of the discrete second derivative, relative to the residual scale
  const double ftol = std::max(1e-14, 10 * problem.laplacian_floor() / r_ref);
  sundials::check(KINInit(mem.get(), kinsol_residual, u.get()), "KINInit");
  sundials::check(KINSetErrHandlerFn(mem.get(), sundials::silent_kinsol_error, nullptr), "KINSetErrHandlerFn");
  sundials::check(KINSetInfoHandlerFn(mem.get(), sundials::silent_kinsol_info, nullptr), "KINSetInfoHandlerFn");
  sundials::check(KINSetUserData(mem.get(), const_cast<ReactionDiffusion*>(&problem)), "KINSetUserData");
  sundials::check(KINSetLinearSolver(mem.get(), ls.get(), J.get()), "KINSetLinearSolver");
  sundials::check(KINSetJacFn(mem.get(), kinsol_jacobian), "KINSetJacFn");
  sundials::check(KINSetConstraints(mem.get(), constraints.get()), "KINSetConstraints");
  sundials::check(KINSetFuncNormTol(mem.get(), ftol), "KINSetFuncNormTol");
  sundials::check(KINSetScaledStepTol(mem.get(), 1e-15), "KINSetScaledStepTol");
  sundials::check(KINSetMaxNewtonStep(mem.get(), 1e3 * std::sqrt(double(n))), "KINSetMaxNewtonStep");
  sundials::check(KINSetMaxSetupCalls(mem.get(), 1), "KINSetMaxSetupCalls");  // exact Newton
  sundials::check(KINSetNumMaxIters(mem.get(), 200), "KINSetNumMaxIters");
  const int flag = KINSol(mem.get(), u.get(), KIN_LINESEARCH, uscale.get(), fscale.get());
  long iterations = 0, fevals = 0, jevals = 0;
  KINGetNumNonlinSolvIters(mem.get(), &iterations);
  KINGetNumFuncEvals(mem.get(), &fevals);
  KINGetNumJacEvals(mem.get(), &jevals);
  out.newton_iterations = static_cast<int>(iterations);
  out.residual_evaluations = static_cast<int>(fevals);
  out.jacobian_evaluations = static_cast<int>(jevals);
  const double* up = N_VGetArrayPointer(u.get());
  out.u.assign(up, up + n);
  for (double& v : out.u) v = std::max(v, 0.0);
  std::vector<double> work;
  out.residual = problem.residual(out.u.data(), work);
  out.converged = flag >= 0;  // KIN_SUCCESS, KIN_INITIAL_GUESS_OK, KIN_STEP_LT_STPTOL
  out.status = flag >= 0 ? "ok" : std::string("KINSOL failed: ") + sundials::flag_name(KINGetReturnFlagName(flag));
  if (flag == KIN_STEP_LT_STPTOL) out.converged = out.residual < 1e-6;
  return out;
}

FieldSolve steady(const ReactionDiffusion& problem, std::vector<double> u_start, const std::vector<double>& local,
                  const ReactionDiffusionOptions& opt) {
  const std::size_t n = problem.nodes();
  check_start(u_start, n);
  for (std::size_t i = 0; i < n; ++i)
    if (problem.fixed(i)) u_start[i] = problem.fixed_value(i);
  if (*std::max_element(u_start.begin(), u_start.end()) == 0) {
    FieldSolve out;
    out.u.assign(n, 0.0);
    out.status = "ok (no flow: u = 0 is the only steady state reachable from this start)";
    return out;
  }
  FieldSolve first = newton(problem, u_start);
  // Newton can be drawn to the unstable steady state u = 0 (from a start below the local field
  // the reaction sends its first step past zero). The physical state carries the field where the
  // local field is nonzero; one that has lost it is rejected and the march decides.
  double local_sum = 0, found_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    local_sum += local[i];
    if (local[i] > 0) found_sum += first.u[i];
  }
  if (first.converged && local_sum > 0 && found_sum < 1e-2 * local_sum) {
    first.converged = false;
    first.status = "Newton fell onto u = 0";
  }
  if (first.converged) {
    first.status = "ok (Newton)";
    return first;
  }
  FieldSolve walk = march(problem, u_start, opt, true);
  if (*std::max_element(walk.u.begin(), walk.u.end()) == 0) return walk;
  FieldSolve polish = newton(problem, walk.u);
  polish.steps = walk.steps;
  polish.newton_iterations += walk.newton_iterations + first.newton_iterations;
  polish.residual_evaluations += walk.residual_evaluations + first.residual_evaluations;
  polish.jacobian_evaluations += walk.jacobian_evaluations + first.jacobian_evaluations;
  if (polish.converged) {
    polish.status = "ok (Newton failed from the start; CVODE march then Newton)";
    return polish;
  }
  walk.status = "not converged: " + first.status + "; march: " + walk.status + "; polish: " + polish.status;
  walk.converged = false;
  return walk;
}

}  // namespace nlgran::continuum

#pragma once
// The generic glue of the continuum models that are a reaction-diffusion equation for one field
// u(y) >= 0 on the grid's nodes (ngf-dynamic for the fluidity g, gradient for I):
//   du_i/dtau = rate_i(u) = (1/V_i) sum over the node's links c_l (u_j - u_i) - R_i(u_i),
// vertex-centred finite volumes (control volume V_i, link conductance c_l = D / h_l), fixed
// (Dirichlet) nodes that do not move, zero flux through the other walls. A model supplies the
// conductances and its reaction R_i with dR_i/du and a rate scale; this file owns the SUNDIALS
// side, written once:
//   march:  CVODE, BDF with the tridiagonal band Jacobian, u >= 0 by constraints; until the
//           residual is small (steady) or the last output time, recording the transient;
//   newton: KINSOL Newton with line search and the same Jacobian, scaled by the problem's
//           field and rate scales;
//   steady: Newton from a nonzero start; if Newton fails, or falls onto the state u = 0 where
//           the local field is nonzero (u = 0 is a steady state of every such model, unstable
//           where the flow sustains itself), a march towards the steady state, then Newton.
// The residual reported is max_i |rate_i| / (u_max r_max), r_max the largest rate of the problem
// (the diffusion rate D / H^2 or max |dR/du|-like scale): dimensionless and scale-free.
#include <string>
#include <vector>

#include "continuum/grid.h"

namespace nlgran::continuum {

struct ReactionDiffusionOptions {
  double steady_tolerance = 1e-7;  ///< residual (as above) at which a march counts as steady
  double relative_tolerance = 1e-7;
  double max_time = 1e12;            ///< in the problem's time unit
  std::vector<double> output_times;  ///< record u at these times, increasing
  long max_steps = 200000;
};

struct FieldSolve {
  std::vector<double> u;
  std::string status = "ok";
  bool converged = true;
  int steps = 0, newton_iterations = 0, jacobian_evaluations = 0, residual_evaluations = 0;
  double residual = 0;
};

struct FieldTransient {
  std::vector<double> t;
  std::vector<double> u;  ///< [k * nodes + i]
};

class ReactionDiffusion {
 public:
  /// Conductances D / h_l of the grid's links and its control volumes; no fixed node yet.
  ReactionDiffusion(const Grid& grid, double diffusion);
  virtual ~ReactionDiffusion() = default;

  /// The rate at node i from its diffusion term: diffusion - R_i(u) (the model writes the
  /// expression, so that its rounding is the model's); dR_i/du; a rate scale (|dR/du| or its
  /// order) at node i.
  virtual double rate_at(std::size_t i, double u, double diffusion) const = 0;
  virtual double reaction_derivative(std::size_t i, double u) const = 0;
  virtual double reaction_scale(std::size_t i, double u) const = 0;

  void fix(std::size_t i, double value) { fixed_[i] = 1, fixed_value_[i] = value; }
  bool fixed(std::size_t i) const { return fixed_[i] != 0; }
  double fixed_value(std::size_t i) const { return fixed_value_[i]; }
  std::size_t nodes() const { return n_; }
  /// The smallest rounding-limited residual of the discrete Laplacian (for Newton's tolerance).
  double laplacian_floor() const { return laplacian_floor_; }

  void rate(const double* u, double* r) const;
  /// d rate / du into a band matrix (SUNMatrix); fixed rows get `fixed_diagonal`.
  void jacobian(const double* u, void* band_matrix, double fixed_diagonal) const;
  double rate_scale(const double* u) const;
  double residual(const double* u, std::vector<double>& work) const;

 private:
  std::size_t n_;
  std::vector<double> conductance_, inv_volume_;
  std::vector<char> fixed_;
  std::vector<double> fixed_value_;
  double diffusion_rate_ = 0, laplacian_floor_ = 0;
};

/// March from u_start (see above); `until_steady`: stop at the steady state (or max_time),
/// otherwise at the last output time.
FieldSolve march(const ReactionDiffusion& problem, const std::vector<double>& u_start,
                 const ReactionDiffusionOptions& options, bool until_steady, FieldTransient* transient = nullptr);
/// Newton from u_start.
FieldSolve newton(const ReactionDiffusion& problem, const std::vector<double>& u_start);
/// The steady state from u_start (nonzero), by Newton, else a march then Newton. `local` is the
/// local (gradient-free) field: a solution carrying less than 1% of its sum where it is nonzero
/// has fallen onto u = 0 and is rejected.
FieldSolve steady(const ReactionDiffusion& problem, std::vector<double> u_start, const std::vector<double>& local,
                  const ReactionDiffusionOptions& options);

}  // namespace nlgran::continuum

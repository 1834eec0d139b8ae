#include "continuum/m_matrix_tridiagonal.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace nlgran::continuum {

TridiagonalSolveStatus solve_m_matrix_tridiagonal(const MMatrixTridiagonal& sys, std::vector<double>& g,
                                                  TridiagonalWorkspace& ws) {
  const std::size_t n = sys.reaction.size();
  if (n < 2 || sys.source.size() != n || sys.conductance.size() + 1 != n)
    throw std::invalid_argument("tridiagonal system: inconsistent sizes");
  auto check = [](double v, const char* what) {
    if (!(v >= 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("tridiagonal system: ") + what + " must be finite and >= 0");
  };
  for (double v : sys.conductance) check(v, "conductances");
  for (double v : sys.reaction) check(v, "reactions");
  for (double v : sys.source) check(v, "sources");
  if (sys.first_value) check(*sys.first_value, "the first fixed value");
  if (sys.last_value) check(*sys.last_value, "the last fixed value");

  g.assign(n, 0.0);
  ws.pivot.resize(n);
  ws.inverse_pivot.resize(n);
  ws.rhs.resize(n);
  double* pivot = ws.pivot.data();
  double* inverse = ws.inverse_pivot.data();
  double* rhs = ws.rhs.data();
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t first = sys.first_value ? 1 : 0;
  const std::size_t last = sys.last_value ? n - 2 : n - 1;  // last free node
  if (sys.first_value) g[0] = *sys.first_value;
  if (sys.last_value) g[n - 1] = *sys.last_value;
  if (first > last) return {};  // n == 2 with both ends fixed

  // Forward elimination; e = excess of the previous node (inf for a fixed node).
  double e_prev = sys.first_value ? inf : 0.0;
  double r_over_pivot_prev = sys.first_value ? *sys.first_value : 0.0;  // g-weight carried forward
  for (std::size_t i = first; i <= last; ++i) {
    double e = sys.reaction[i];
    double r = sys.source[i];
    if (i > 0) {
      const double k = sys.conductance[i - 1];
      if (k > 0 && e_prev > 0) e += (e_prev == inf) ? k : k * e_prev / (k + e_prev);
      if (k > 0) r += k * r_over_pivot_prev;
    }
    const double k_right = i + 1 < n ? sys.conductance[i] : 0.0;
    pivot[i] = k_right + e;
    // The reciprocal once, off the chains through g and r (a division costs ~3x a product);
    // a subnormal pivot keeps the division (its reciprocal would overflow).
    inverse[i] = pivot[i] >= std::numeric_limits<double>::min() ? 1.0 / pivot[i] : 0.0;
    rhs[i] = r;
    e_prev = e;
    r_over_pivot_prev = inverse[i] > 0 ? r * inverse[i] : pivot[i] > 0 ? r / pivot[i] : 0.0;
  }
  // Back substitution. A zero pivot closes a chain of nodes with no reaction and no fixed value
  // (a Neumann Laplacian alone): g is undetermined there up to a constant; we take g = 0.
  TridiagonalSolveStatus status;
  for (std::size_t i = last + 1; i-- > first;) {
    const double num = rhs[i] + (i + 1 < n ? sys.conductance[i] * g[i + 1] : 0.0);
    if (inverse[i] > 0) {
      g[i] = num * inverse[i];
    } else if (pivot[i] > 0) {
      g[i] = num / pivot[i];
    } else {
      g[i] = 0.0;
      status.singular = true;
      ++status.undetermined_nodes;
    }
  }
  return status;
}

}  // namespace nlgran::continuum

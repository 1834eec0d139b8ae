#pragma once
// Direct solve of the tridiagonal system of a diffusion-reaction balance on the grid nodes
//   sum over the node's links  k_l (g_i - g_j)  +  s_i g_i  =  r_i ,       i = 0..n-1,
// with link conductances k_l >= 0 (link l joins nodes l and l+1), reactions s_i >= 0 and sources
// r_i >= 0, and optionally a fixed value at the first and/or last node (Dirichlet).
// The matrix is an M-matrix. The elimination is written without any subtraction: the pivot of
// node i is k_{i} + e_i with the excess e_i = s_i + k_{i-1} e_{i-1} / (k_{i-1} + e_{i-1}) >= 0,
// so every intermediate and every g_i is a sum of non-negative terms: g >= 0 by construction and
// the relative accuracy does not degrade when s << k (cooperativity length >> grid, the
// near-singular case of a Neumann Laplacian). Cost: O(n), one pass each way.
#include <optional>
#include <vector>

namespace nlgran::continuum {

struct MMatrixTridiagonal {
  std::vector<double> conductance;  ///< n-1 links
  std::vector<double> reaction;     ///< n nodes
  std::vector<double> source;       ///< n nodes
  std::optional<double> first_value, last_value;
};

struct TridiagonalSolveStatus {
  bool singular = false;       ///< some nodes were undetermined (no reaction, no fixed value)
  int undetermined_nodes = 0;  ///< zero pivots met; g = 0 on their chains
};

/// Buffers of the elimination, kept between solves of the same size (no allocation then).
struct TridiagonalWorkspace {
  std::vector<double> pivot, inverse_pivot, rhs;
};

/// Solve into g (resized to n). Throws std::invalid_argument on negative or non-finite input.
TridiagonalSolveStatus solve_m_matrix_tridiagonal(const MMatrixTridiagonal& system, std::vector<double>& g,
                                                  TridiagonalWorkspace& workspace);
inline TridiagonalSolveStatus solve_m_matrix_tridiagonal(const MMatrixTridiagonal& system, std::vector<double>& g) {
  TridiagonalWorkspace workspace;
  return solve_m_matrix_tridiagonal(system, g, workspace);
}

}  // namespace nlgran::continuum

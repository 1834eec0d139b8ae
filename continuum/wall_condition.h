#pragma once
// Wall conditions for the fluidity g at the two walls (docs/reference.md, "Continuum models"; scene
// key model.wall_bc):
//   neumann  g' = 0 (default)
//   local    g = g_loc(mu_wall, P_wall)
//   zero     g = 0
//   value    g = a given value (for analytic tests and for callers that know g at a wall)
#include <stdexcept>
#include <string>

namespace nlgran::continuum {

struct WallCondition {
  enum class Kind { neumann, local, zero, value };
  Kind kind = Kind::neumann;
  double value = 0.0;  ///< for Kind::value

  static WallCondition neumann() { return {Kind::neumann, 0.0}; }
  static WallCondition zero() { return {Kind::zero, 0.0}; }
  static WallCondition local() { return {Kind::local, 0.0}; }
  static WallCondition fixed(double g) { return {Kind::value, g}; }

  /// From the scene key: "neumann", "local" or "zero".
  static WallCondition from_key(const std::string& key) {
    if (key == "neumann") return neumann();
    if (key == "local") return local();
    if (key == "zero") return zero();
    throw std::invalid_argument("wall_bc '" + key + "' (allowed: neumann, local, zero)");
  }
  bool is_dirichlet() const { return kind != Kind::neumann; }
};

struct WallConditions {
  WallCondition bottom, top;
};

}  // namespace nlgran::continuum

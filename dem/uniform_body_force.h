#pragma once
// BodyForce policy of the walled flows (docs/reference.md, "Physics as built"): f = m_i g on every
// mobile grain, with g = (gx, gy) in units of P_w / (rho d) (so |g| = G, the scene's `gravity`):
// PSG gravity (0, -G), PF drive (+G, 0). PS uses NoBodyForce (engine.h) and compiles none of this.
namespace nlgran::dem {

struct UniformBodyForce {
  static constexpr bool enabled = true;
  double gx = 0, gy = 0;
  void add(double mass, double& fx, double& fy) const {
    fx += mass * gx;
    fy += mass * gy;
  }
};

}  // namespace nlgran::dem

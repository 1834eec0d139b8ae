#pragma once
// Damping of the linear spring-dashpot normal contact from a measurable restitution.
//
// Normal force f_n = k_n delta + eta_n d(delta)/dt, clamped to f_n >= 0 (no attraction), with
// eta_n = 2 zeta sqrt(m_eff k_n). Because of the clamp the contact ends when f_n reaches 0, before
// the overlap closes, so the textbook relation e = exp(-pi zeta / sqrt(1 - zeta^2)) (which DESIGN
// 1.1 writes as eta_n = 2 sqrt(m_eff k_n) (-ln e)/sqrt(pi^2 + ln^2 e)) overestimates the
// restitution: for e = 0.5 it gives a measured e of 0.550. We solve instead for the zeta at which
// the clamped collision returns e exactly (Schwager & Poeschel, Granular Matter 9, 465 (2007)):
//   omega = omega_0 sqrt(1 - zeta^2), beta = zeta omega_0,
//   the force vanishes at omega t* = pi - atan2(2 beta omega, omega^2 - beta^2),
//   e = exp(-beta t*) |cos(omega t*) - (beta/omega) sin(omega t*)|.
// zeta depends on e only, so it is one number for all pairs.

namespace nlgran::dem {

/// Restitution of a clamped linear spring-dashpot collision with damping ratio zeta in [0, 1).
double clamped_restitution(double damping_ratio);

/// Damping ratio zeta in [0, 1) whose clamped collision has restitution e. Throws
/// InputError-free std::domain_error if e is below what an underdamped contact can give.
double damping_ratio_for_restitution(double restitution);

/// Smallest restitution reachable with an underdamped clamped contact.
double minimum_restitution();

/// DESIGN 1.1: binary collision time t_c = pi / sqrt(k/m_eff - (eta/2 m_eff)^2) for two grains of
/// the mean diameter d = 1, with eta from the damping ratio: t_c = pi / (omega_0 sqrt(1 - zeta^2)).
double mean_collision_time(double normal_stiffness, double damping_ratio);

}  // namespace nlgran::dem

#pragma once
// How one mode of a linear system M ẍ + D ẋ + K x = 0 relaxes: its modal mass m = φᵀMφ,
// damping c = φᵀDφ and stiffness k = φᵀKφ give m s² + c s + k = 0. The mode is overdamped
// (creeps to rest without oscillating) when c² >= 4 m k, i.e. damping ratio ζ = c / 2√(km) >= 1.
// Implicit Euler, which every component steps with, keeps that line exactly: its step of this
// mode has real, positive eigenvalues if and only if c² >= 4 m k (the characteristic equation
// (m + hc + h²k) z² − (2m + hc) z + m = 0 has discriminant h²(c² − 4mk)), so an overdamped mode
// is stepped without any oscillation, at every h.

namespace filosim {

struct ModeDamping {
  double mass = 0.0;             ///< m [mg] (or mg·µm² for a rotation)
  double damping = 0.0;          ///< c
  double stiffness = 0.0;        ///< k > 0
  double damping_ratio() const;  ///< ζ = c / (2 √(k m))
  bool overdamped() const { return damping_ratio() >= 1.0; }
  /// The slower decay time of the mode [s]: 1/|Re s| of its slower root, (c + √(c² − 4mk))/(2k)
  /// when overdamped (→ c/k as m → 0), 2m/c (the envelope) otherwise; infinite when c = 0.
  double time_constant_s() const;
};

/// The mode of M-normalised eigenvalue λ = ω² under Rayleigh damping, plus any other modal
/// damping (a drag's φᵀΞφ): m = 1, k = λ, c = r_M + r_K λ + other_damping.
ModeDamping rayleigh_mode(double eigenvalue, double rayleigh_mass_per_s,
                          double rayleigh_stiffness_s, double other_damping = 0.0);

}  // namespace filosim

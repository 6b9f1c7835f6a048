#pragma once
// The mean (time-averaged, second-order) horizontal drift force on a body in regular waves
// at zero forward speed, from the far field: the mean momentum flux through a vertical
// control cylinder S_C at radius R → ∞ (Maruo 1960; Newman 1967, "The drift force and
// moment on ships in waves", J. Ship Res. 11(1)). Frame, signs and time dependence are those
// of frequency_domain.hpp (z up, Re{· e^{iωt}}, waves of unit amplitude travelling along
// (cos β, sin β)).
//
// With n out of the fluid volume on S_C and the total linear potential φ = φ_I + φ_S,
//   F̄ = −∮ ¼ρg|ζ|² n R dθ + ∬ [¼ρ|∇φ|² n − ½ρ Re{∇φ (∂φ/∂R)*}] dS,   ζ = −(iω/g) φ(z = 0):
// the waterline strip carries ½ρgζ², the mean pressure below z = 0 is −¼ρ|∇φ|².
// φ_S = φ_D + Σ_j iω ξ_j φ_j is the scattered and radiated field of the source distribution
// σ = σ_D + Σ_j iω ξ_j σ_j, with far field φ_S ≈ −2πiK √(2/(πKR)) e^{−i(KR − π/4)} e^{Kz} H(θ)
// (BemBody::kochin_function). The incident wave alone carries no net flux; the scattered
// field alone gives −2πρK² ∫|H|² (cos θ, sin θ) dθ; the cross terms, by stationary phase at
// θ = β (the backward point θ = β + π drops out), 2πρω Re H(β) (cos β, sin β):
//   F̄x = 2πρω cos β Re H(β) − 2πρK² ∫₀^{2π} |H(θ)|² cos θ dθ,
//   F̄y = 2πρω sin β Re H(β) − 2πρK² ∫₀^{2π} |H(θ)|² sin θ dθ.
// The mean energy flux through S_C vanishes when nothing dissipates (a fixed body, or a
// free one whose only damping is wave radiation): the optical theorem
//   g Re H(β) = ωK ∫₀^{2π} |H(θ)|² dθ,
// with which F̄x = 2πρK² ∫|H|² (cos β − cos θ) dθ, Maruo's form. Its residual is reported
// as a check of the discretisation. The θ integrals use the periodic trapezoidal rule.
//
// Validation (tests/solver/mean_drift_test.cpp): Havelock's (1940) drift force on a fixed
// vertical cylinder, and the optical theorem for fixed and floating bodies.
#include <cstddef>

#include "solver/radiation/frequency_domain.hpp"

namespace broach::radiation {

/// Mean drift force per unit wave amplitude squared (N/m²), mesh frame.
struct MeanDrift {
  double surge = 0.0;  ///< F̄x
  double sway = 0.0;   ///< F̄y
  /// (g Re H(β) − ωK∫|H|²) / (ωK∫|H|²): 0 for an exact solution with no dissipation.
  double energy_residual = 0.0;
};

/// Far-field mean drift of the body in the wave of heading r.heading_rad[heading_index],
/// moving with `motion` ξ (m and rad per m of wave amplitude, about the body's reference
/// point; zero for a body held fixed). `r` must come from body.solve(ω, headings, true).
/// `n_theta` ≥ 16 directions. Throws std::invalid_argument on a result without source
/// strengths, a bad heading index or too few directions.
MeanDrift far_field_mean_drift(const BemBody& body, const FrequencyResult& r,
                               std::size_t heading_index,
                               const Vector6cd& motion = Vector6cd::Zero(), int n_theta = 720);

/// Linear motion of a freely floating body about the reference point x_R, per unit wave
/// amplitude: [−ω²(M + A) + iωB + C] ξ = X^FK + X^D (mass and restoring about x_R, the
/// units of FrequencyResult).
Vector6cd floating_response(const FrequencyResult& r, std::size_t heading_index,
                            const Matrix6d& mass, const Matrix6d& restoring);

}  // namespace broach::radiation

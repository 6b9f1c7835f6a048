#pragma once
// Forward speed for the vertical-plane motions (heave, pitch) of a ship from the zero-speed
// panel solution (frequency_domain.hpp): the encounter frequency, the Salvesen–Tuck–
// Faltinsen (1970) speed corrections of the added mass and damping, and the heave and
// pitch response in regular waves. docs/wigley.md validates it on Journée's (1992) Wigley
// hulls.
//
// Frame and signs: the mesh frame of frequency_domain.hpp (x forward, y to port, z up,
// z = 0 the calm free surface), time dependence Re{· e^{iωt}}, the ship advancing at speed
// U along +x, heading β = direction the waves travel (β = π: head seas). Mode 3 is heave
// (up), mode 5 pitch, a positive rotation about +y, which puts the bow DOWN: the vertical
// displacement of a hull point is η3 − (x − x_R) η5. That is STF's own convention, so their
// formulas apply unchanged.
//
// Encounter frequency (deep water, k = ω²/g):   ω_e = ω − k U cos β.
//
// STF (1970, Table 1) with zero-speed 3D coefficients A⁰(ω_e), B⁰(ω_e) in place of the
// strip integrals, and without the transom ("end") terms, which vanish for a hull whose
// aftmost section has zero area (a Wigley hull ends in a point):
//   A33 = A33⁰                       B33 = B33⁰
//   A35 = A35⁰ − (U/ω_e²) B33⁰        B35 = B35⁰ + U A33⁰
//   A53 = A53⁰ + (U/ω_e²) B33⁰        B53 = B53⁰ − U A33⁰
//   A55 = A55⁰ + (U²/ω_e²) A33⁰       B55 = B55⁰ + (U²/ω_e²) B33⁰
// (row = force, column = motion; the matrices are no longer symmetric). With a bow-up
// pitch convention the four coupling corrections change sign.
//
// Excitation: the zero-speed Froude–Krylov + diffraction force at the wave frequency ω and
// heading β (the incident wave seen in the ship frame has wave number k = ω²/g; only its
// time dependence becomes e^{iω_e t}). Optionally STF's speed term of the diffraction
// pitch moment, built like the B53/A53 correction above (the sectional diffraction force
// h3 weighted by −(x + U/(iω_e)) instead of −x):
//   X5^D(U) = X5^D(0) − (U/(iω_e)) X3^D(0).
// Froude–Krylov and the heave diffraction force are not corrected.
//
// Response:  [−ω_e² (M + A(U)) + iω_e B(U) + C] x = X,   x = (η3, η5) per unit wave amplitude.
#include <Eigen/Core>
#include <complex>
#include <span>

#include "solver/radiation/frequency_domain.hpp"

namespace broach::radiation {

using Matrix2cd = Eigen::Matrix2cd;
using Vector2cd = Eigen::Vector2cd;

/// ω_e = ω − (ω²/g) U cos β, rad/s (may be ≤ 0 in following seas). ω rad/s, U m/s, β rad.
double encounter_frequency(double omega, double speed, double heading_rad, double g);

/// The wave frequency met at encounter frequency ω_e in head seas (β = π), the positive
/// root of ω + ω² U/g = ω_e: ω = (√(1 + 4Uω_e/g) − 1)/(2U/g); ω_e for U = 0.
double head_seas_wave_frequency(double omega_e, double speed, double g);

/// Heave–pitch (modes 3, 5) added mass and damping, rows/columns (heave, pitch): kg, kg·m,
/// kg·m² and the same per s.
struct HeavePitchCoefficients {
  Eigen::Matrix2d added_mass = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d damping = Eigen::Matrix2d::Zero();
};

/// The heave–pitch block of a 6x6 zero-speed result (modes 3 and 5).
HeavePitchCoefficients heave_pitch_block(const FrequencyResult& zero_speed);

/// STF corrections above, from zero-speed coefficients at the encounter frequency
/// omega_e (rad/s, > 0) and speed U (m/s). Exact algebra, no end terms.
HeavePitchCoefficients stf_forward_speed(const HeavePitchCoefficients& zero_speed, double omega_e,
                                         double speed);

/// Rigid-body mass and hydrostatic restoring of heave and pitch about the reference point
/// x_R of the panel solution, which must be the centre of gravity G.
struct HeavePitchBody {
  double mass_kg = 0.0;       ///< > 0
  double I55_kg_m2 = 0.0;     ///< pitch moment of inertia about G, > 0
  Eigen::Matrix2d restoring;  ///< C33, C35 = C53, C55 (N/m, N, N·m)
};

/// Mass and restoring of a freely floating body at rest: m = ρ∇, I55 = m k_yy²,
/// C33 = ρg A_wp, C35 = C53 = −ρg A_wp (x_F − x_G), C55 = ρg [I_L + A_wp (x_F − x_G)² +
/// ∇ (z_B − z_G)] (I_L about the waterplane centroid x_F). Lengths in m, the mesh frame.
HeavePitchBody floating_heave_pitch_body(double volume_m3, double waterplane_area_m2,
                                         double waterplane_I_L_m4, double x_F, double z_B,
                                         const Eigen::Vector3d& G, double k_yy_m, double rho,
                                         double g);

struct SpeedCorrectionOptions {
  /// STF's speed term of the diffraction pitch moment (header comment). On by default.
  bool diffraction_pitch_term = true;
};

/// Heave and pitch in regular waves.
struct HeavePitchResponse {
  double omega = 0.0;                        ///< wave frequency, rad/s
  double omega_e = 0.0;                      ///< encounter frequency, rad/s
  HeavePitchCoefficients coefficients;       ///< A(U), B(U) at ω_e
  Vector2cd excitation = Vector2cd::Zero();  ///< (X3, X5) per unit wave amplitude, N/m, N
  Vector2cd motion = Vector2cd::Zero();      ///< (η3 m, η5 rad) per unit wave amplitude (1/m)
};

/// Response from two zero-speed results: `at_wave` solved at the wave frequency ω with the
/// heading β = at_wave.heading_rad[heading_index] (excitation), `at_encounter` at ω_e
/// (radiation). Throws std::invalid_argument if at_encounter.omega is not ω_e to 1e-9
/// relative, or if ω_e ≤ 0.
HeavePitchResponse heave_pitch_response(const FrequencyResult& at_wave, std::size_t heading_index,
                                        const FrequencyResult& at_encounter, double speed,
                                        const HeavePitchBody& body,
                                        const SpeedCorrectionOptions& options = {});

/// The same, solving the panel method at ω and at ω_e (one solve if they coincide).
HeavePitchResponse heave_pitch_response(const BemBody& bem, double omega, double heading_rad,
                                        double speed, const HeavePitchBody& body,
                                        const SpeedCorrectionOptions& options = {});

}  // namespace broach::radiation

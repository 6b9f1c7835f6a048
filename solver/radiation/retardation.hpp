#pragma once
// Retardation functions of the Cummins equation (Cummins 1962; Ogilvie 1964) from a
// hydrodynamic database (hydro_database.hpp), in the database's frame (BEM mesh frame,
// z up) about its reference point:
//
//   K_ij(t) = (2/π) ∫_0^∞ B_ij(ω) cos(ωt) dω,      H_ij(t) = ∫_0^t K_ij(s) ds,
//
// and Ogilvie's relations back to the frequency domain:
//
//   B_ij(ω) = ∫_0^∞ K_ij(t) cos(ωt) dt,   A_ij(ω) = A∞_ij − (1/ω) ∫_0^∞ K_ij(t) sin(ωt) dt,
//   A_ij(0) = A∞_ij − ∫_0^∞ t K_ij(t) dt.
//
// B(ω) between the database frequencies is linear, so the cosine transform is exact
// segment by segment (a linear Filon rule: no aliasing at any t). Below the first
// database frequency ω_1, B = B(ω_1)(ω/ω_1)³ from B(0) = 0: in infinite depth a 3D body
// radiates no waves at ω → 0, and heave and pitch damping grow as ω³ (Haskind: B ~ ω k
// |X|²/ρg², X → ρ g A_wp; Hulme's hemisphere B33/ρVω ≈ 2Ka). A linear ramp would make
// A(0) = A∞ + (2/π)∫B/ω² dω diverge logarithmically. Above the last frequency ω_N the tail
// B(ω) = B(ω_N) (ω_N/ω)^n is used, with n fitted per term by least squares on log|B|
// over the last quarter of the frequencies (at least 3 points, all of B(ω_N)'s sign),
// clamped to [2, 8]; n = 3 when the fit is not possible (sign changes). 3D bodies
// decay algebraically: the floating hemisphere's heave B falls as about ω^-5.5 at
// Ka 5–10 (Hulme 1982). The tail is integrated up to 100 ω_N on a geometric grid.
//
// A∞ is the database's infinite-frequency limit (the Rankine φ = 0 solution); the
// Ogilvie relation gives an independent estimate (ogilvie_infinite_added_mass), a check.
#include <Eigen/Core>
#include <array>
#include <complex>
#include <vector>

#include "solver/radiation/hydro_database.hpp"

namespace broach::radiation {

struct RetardationOptions {
  double dt_s = 0.01;        ///< table step, s, > 0
  double duration_s = 30.0;  ///< table length, s, > dt_s (K is taken as 0 beyond)
};

/// High-frequency tail of one damping term: B(ω) = b_last (ω_last/ω)^exponent, ω > ω_last.
struct DampingTail {
  double exponent = 3.0;
  double b_last = 0.0;
};

/// K(t) and H(t) tabulated at t_k = k dt, k = 0..n-1, in the database's frame.
struct RetardationFunctions {
  double dt_s = 0.01;
  std::vector<Matrix6d> K;                            ///< kg/s², kg·m/s², kg·m²/s²
  std::vector<Matrix6d> H;                            ///< ∫_0^t K: kg/s, ...
  Matrix6d added_mass_infinite = Matrix6d::Zero();    ///< A∞ (the database's)
  std::array<std::array<DampingTail, 6>, 6> tails{};  ///< [i][j]
  double duration() const { return dt_s * static_cast<double>(K.size() - 1); }
  /// Linear interpolation in the table; zero beyond its end, K(−t) = K(t).
  Matrix6d K_at(double t) const;
};

/// Tabulates the retardation functions of `db` (at least 2 frequencies, increasing, > 0).
/// Throws std::invalid_argument for an unusable database or options.
RetardationFunctions retardation_functions(const HydroDatabase& db,
                                           const RetardationOptions& opt = {});

/// One term: K(t) = (2/π) ∫ B cos(ωt) dω of the piecewise-linear B on `omega` (with the
/// low-frequency ramp below omega[0]) plus `tail`, at each t of `times`.
std::vector<double> damping_cosine_transform(const std::vector<double>& omega,
                                             const std::vector<double>& b, const DampingTail& tail,
                                             const std::vector<double>& times);

/// ∫ f(x) e^{i s x} dx of the piecewise-linear f on the nodes x (increasing): exact for
/// every s (linear Filon rule). Real part: the cosine transform, imaginary: the sine.
std::complex<double> linear_fourier(const double* x, const double* f, std::size_t n, double s);

/// The tail fit described above for one term.
DampingTail fit_damping_tail(const std::vector<double>& omega, const std::vector<double>& b);

/// Ogilvie: ∫_0^T K(t) cos(ωt) dt (the damping B(ω)) and A∞ − (1/ω)∫_0^T K(t) sin(ωt) dt
/// (the added mass A(ω)), K linear between the table points, T the table length. ω > 0.
Matrix6d ogilvie_damping(const RetardationFunctions& r, double omega);
Matrix6d ogilvie_added_mass(const RetardationFunctions& r, double omega);
/// A(0) = A∞ − ∫_0^T t K(t) dt.
Matrix6d ogilvie_zero_frequency_added_mass(const RetardationFunctions& r);
/// The A∞ that fits A(ω) + (1/ω)∫K sin(ωt) dt best over the database frequencies
/// (the mean of that estimate over them): a check on the database's A∞.
Matrix6d ogilvie_infinite_added_mass(const HydroDatabase& db, const RetardationFunctions& r);

}  // namespace broach::radiation

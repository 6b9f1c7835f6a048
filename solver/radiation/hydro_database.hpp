#pragma once
// The hydrodynamic database of one hull (issue 7): the frequency-domain panel method's
// results over a list of frequencies, computed once per (hull, variant, mesh resolution)
// and reused by every run of a sweep.
//
// Frame and reference point: the BEM mesh frame (frequency_domain.hpp): x forward, y to
// port, z up, z = 0 the mean free surface; forces and moments about `reference_point_m`
// (the centre of gravity for a case, the mesh origin for `broach bem --mesh`). This is
// WAMIT's frame, so .1/.3 files map one to one; the time-domain force models turn the
// matrices into the body frame b (added_mass_z_up_to_body()).
// Time dependence Re{· e^{iωt}}; excitation per unit wave amplitude, phase relative to the
// crest at the mesh origin; heading β = the direction the waves travel, from +x towards +y.
#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/radiation/frequency_domain.hpp"

namespace broach::radiation {

struct HydroDatabase {
  /// What the database was computed for: a hash of the wetted mesh (vertex coordinates
  /// and triangles as used), ρ, g, the reference point and the options; a run refuses a
  /// database whose key does not match its own hull (docs/bem.md).
  std::string hull_key;
  std::string description;  ///< human-readable: case name, variant, panels

  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.81;
  Eigen::Vector3d reference_point_m = Eigen::Vector3d::Zero();
  std::size_t panel_count = 0;

  std::vector<double> omega_rad_s;   ///< increasing, > 0
  std::vector<Matrix6d> added_mass;  ///< per ω: kg, kg·m, kg·m²
  std::vector<Matrix6d> damping;     ///< per ω: kg/s, kg·m/s, kg·m²/s
  Matrix6d added_mass_zero = Matrix6d::Zero();      ///< ω → 0 limit
  Matrix6d added_mass_infinite = Matrix6d::Zero();  ///< ω → ∞ limit (A∞ of Cummins)

  std::vector<double> heading_rad;  ///< β per excitation column
  /// [ω][heading]: complex force per unit wave amplitude (N/m, N·m/m).
  std::vector<std::vector<Vector6cd>> froude_krylov;
  std::vector<std::vector<Vector6cd>> diffraction;
};

}  // namespace broach::radiation

#pragma once
// WAMIT numeric output files .1 (added mass and damping) and .3 (exciting forces), the
// format WAMIT, NEMOH/BEMRosetta and Capytaine exchange (WAMIT User Manual, "Numeric
// output files"): whitespace-separated columns, the first one the wave period in s.
//
//   .1   PER  I  J  Ā_ij  B̄_ij        Ā_ij = A_ij/(ρ L^k),  B̄_ij = B_ij/(ρ L^k ω)
//        PER = −1: infinite period (ω → 0), PER = 0: zero period (ω → ∞); those lines
//        carry Ā only.  k = 3 (i, j ≤ 3), 4 (one of them ≤ 3), 5 (i, j ≥ 4).
//   .3   PER  β_deg  I  |X̄_i|  arg X̄_i (deg)  Re X̄_i  Im X̄_i
//        X̄_i = X_i/(ρ g A L^m), m = 2 (i ≤ 3), 3 (i ≥ 4), A the wave amplitude (1 m here).
// L is WAMIT's ULEN. WAMIT's .3 is the total exciting force (Froude–Krylov + scattering);
// its optional .3fk and .3sc files, same layout, hold the two parts, and broach writes
// all three. Time dependence Re{· e^{iωt}}, heading β the direction the waves travel from
// +x towards +y, z up: WAMIT's conventions and the database's (hydro_database.hpp), so no
// sign changes are needed. Forces and moments are about the database's reference point.
#include <filesystem>
#include <string>

#include "solver/radiation/hydro_database.hpp"

namespace broach::radiation {

/// Writes PREFIX.1, PREFIX.3, PREFIX.3fk and PREFIX.3sc (each to a temporary name,
/// renamed when complete). `ulen` > 0, m. Throws std::runtime_error on I/O failure.
void write_wamit(const HydroDatabase& db, const std::string& prefix, double ulen = 1.0);

/// Reads PREFIX.1 and PREFIX.3 (and PREFIX.3fk / .3sc if both exist: then the split
/// between Froude–Krylov and diffraction is kept; otherwise the total of .3 goes into
/// `diffraction` and `froude_krylov` is zero, which the description says). Dimensional
/// again with ρ, g and ulen. Periods in any order; the database is sorted by ω. Entries
/// missing from the files are zero. Throws std::invalid_argument naming the file and
/// line of every problem (unreadable numbers, an index outside 1..6, a period of .3
/// that .1 lacks, ...).
HydroDatabase read_wamit(const std::string& prefix, double rho, double g, double ulen = 1.0);

}  // namespace broach::radiation

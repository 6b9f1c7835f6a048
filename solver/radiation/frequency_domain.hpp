#pragma once
// Linear radiation and diffraction in the frequency domain by a 3D source panel method on
// the mean wetted surface, infinite depth, time dependence Re{· e^{iωt}} (WAMIT's).
//
// Potentials per unit body velocity in mode j (j = 1..6 about the reference point x_R) and
// the diffraction potential per unit wave amplitude are source distributions
//   φ(x) = Σ_k σ_k ∫_{T_k} G(x, ξ; K) dS_ξ,   G = 1/r + 1/r' + 2K F  (green_function.hpp),
// with the Neumann condition at each panel centroid x_i (n out of the body, into the water):
//   −2π σ_i − ½ H_i S_i(x_i) σ_i + Σ_k σ_k n_i·∇∫_{T_k}(G − 1/r δ_ik) dS = b_i,
//   b_i = n_j(x_i) (radiation), b_i = −∂φ_I/∂n(x_i) (diffraction),
// the same self term and curvature correction as the Rankine solver (rankine_added_mass.hpp).
// Rankine parts (1/r and the rigid-wall image 1/r') use the exact triangle integrals of
// rankine_source.hpp; they do not depend on ω and are assembled once per body. The wave
// part 2K F is integrated with 12 points (4 sub-triangles × 3) near the image of the panel
// (within 4 panel diameters), 3 points where K·diameter > 0.3, else the centroid.
//
// Forces (n into the water, p = −ρ ∂Φ/∂t):
//   radiation:  A_ij − i B_ij/ω = −ρ ∫_S φ_j n_i dS
//   incident wave of unit amplitude, heading β (direction of travel (cos β, sin β, 0)):
//     φ_I = (i g/ω) e^{Kz} e^{−iK(x cos β + y sin β)},  η = Re{e^{i(ωt − K(x cos β + y sin β))}}
//   Froude–Krylov  X^FK_i = iωρ ∫ φ_I n_i dS,   diffraction  X^D_i = iωρ ∫ φ_D n_i dS,
//   Haskind        X^D_i = −iωρ ∫ φ_i ∂φ_I/∂n dS  (a check: the same from the radiation
//                  potentials; Newman 1977, §6.18).
// Complex amplitudes per unit wave amplitude (N/m, N·m/m), phase relative to the crest at
// the origin, in the mesh frame.
//
// Port–starboard symmetry: when every panel (body and lid) has a distinct mirror image in
// y = 0 (vertices within `symmetry_tolerance` of the length scale), the N unknowns split
// into two independent systems of N/2 on the port half (centroid y > 0): with m(k) the
// mirror of panel k, the symmetric system has influence A(i, k) + A(i, m(k)) and the
// antisymmetric one A(i, k) − A(i, m(k)). Modes 1, 3, 5 (surge, heave, pitch: n_j even in
// y) are symmetric, 2, 4, 6 antisymmetric; the diffraction right-hand side b is split into
// (b_i ± b_m(i))/2 and the two solutions added back. Half the Green-function evaluations
// and a quarter of the LU work; the results equal the full solve to round-off (tested).
// Otherwise (or with `use_symmetry` off) the full system is solved.
//
// Irregular frequencies: the plain source formulation fails near the eigenfrequencies of
// the interior problem (ψ = 0 on the body, the free-surface condition on the interior
// waterplane). With `irregular_frequency_lid` the source distribution is extended
// onto a lid S_L in z = 0 inside the waterline and ∂φ/∂z = 0 is imposed at the lid
// centroids, approached from inside the body (the extended boundary integral equation of
// Kleinman 1982 and Lee, Newman & Zhu 1996, in its source form). On the lid the single
// layer gives ∂φ/∂z = Kφ + 4πσ from below, so the lid rows read 4πσ_i + Σ_k σ_k ∂/∂z ∫ 2K F.
// An interior solution would then have ψ = 0 on the body and ∂ψ/∂z = 0 on the lid, a
// mixed problem with no eigenvalues, while the exterior potential still satisfies every
// exterior condition, so it is unchanged where the plain method is regular.
// The lid is a source sheet that ends at the waterline, where the normal velocity it
// induces has a logarithmic singularity (the edge of a sheet); a body centroid lies only
// a third of a panel below it. The body rows of lid panels near the waterline therefore
// take the normal velocity averaged over the body panel (192 points for the Rankine part,
// 12 for the wave part) instead of its value at the centroid. Without this the lid cost
// accuracy that grew with K (hemisphere heave B33 at Ka = 5: +9.9% against +2.8% with it,
// 992 + 288 panels); docs/bem.md has the convergence tables.
#include <Eigen/Core>
#include <complex>
#include <span>
#include <vector>

#include "solver/geometry/mesh.hpp"
#include "solver/radiation/rankine_added_mass.hpp"
#include "solver/radiation/rankine_source.hpp"

namespace broach::radiation {

using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

struct BemOptions {
  double rho = 1025.0;  ///< water density, kg/m^3, > 0
  double g = 9.81;      ///< gravity, m/s^2, > 0
  /// The Rankine solver's self-curvature correction (RankineOptions), on by default.
  bool self_curvature_correction = true;
  double sharp_edge_deg = 30.0;  ///< crease angle, deg, 0..180 (RankineOptions)
  /// Remove irregular frequencies with an interior waterplane lid (see above). Needs every
  /// waterline loop to be star-shaped about its centroid (hulls and bodies of revolution
  /// are); otherwise the constructor throws. Off by default: it adds unknowns (the
  /// hemisphere: 29% more, the LU twice the cost), and a database can instead flag and
  /// interpolate the irregular frequencies (hydro_database.hpp). Needed for accurate
  /// results just above an irregular frequency (docs/bem.md).
  bool irregular_frequency_lid = false;
  /// Lid panel size, m (0: the waterline's mean edge length). Either way the lid is
  /// coarsened to at most half as many panels as the body (waterplane_lid.hpp): a ship's
  /// waterline at the hull's resolution would give a lid larger than the hull.
  double lid_panel_size = 0.0;
  /// Split into symmetric and antisymmetric half systems when the mesh is y-symmetric.
  bool use_symmetry = true;
  /// Mirror-vertex match tolerance, as a fraction of the mesh's bounding-box diagonal.
  double symmetry_tolerance = 1e-6;
};

/// One frequency.
struct FrequencyResult {
  double omega = 0.0;                          ///< rad/s
  double wave_number = 0.0;                    ///< K = ω²/g, 1/m
  Matrix6d added_mass = Matrix6d::Zero();      ///< kg, kg·m, kg·m², about x_R, mesh frame
  Matrix6d damping = Matrix6d::Zero();         ///< kg/s, kg·m/s, kg·m²/s
  std::vector<double> heading_rad;             ///< β per excitation entry
  std::vector<Vector6cd> froude_krylov;        ///< per heading
  std::vector<Vector6cd> diffraction;          ///< per heading, direct (φ_D solved)
  std::vector<Vector6cd> diffraction_haskind;  ///< per heading, from the radiation potentials
  Eigen::MatrixXcd radiation_potential;  ///< panels x 6, φ_j at the centroids (m²/s per m/s)
  /// Estimated reciprocal condition number (1-norm, Eigen's PartialPivLU::rcond) of the
  /// system matrix, the smaller of the two halves when symmetric. It drops sharply at the
  /// irregular frequencies of the plain source method (docs/bem.md), which is how the
  /// database flags them.
  double reciprocal_condition = 0.0;
  /// Source strengths σ of every panel of BemBody::panels() (body, then lid) x (6 radiation
  /// modes, then one column per heading: the diffraction problem), per unit velocity or
  /// unit wave amplitude. Filled only when solve() is asked to keep them (the far field of
  /// mean_drift.hpp needs them); empty otherwise.
  Eigen::MatrixXcd source_strength;
};

/// The body panels BemBody makes of `wetted` (internal and zero-area triangles left out),
/// without assembling anything.
std::vector<SourcePanel> bem_body_panels(const Mesh& wetted);

/// A wetted surface prepared for any number of frequencies: panels, curvature and the
/// frequency-independent Rankine influence matrices. Immutable after construction and
/// safe to use from several threads at once (each solve() owns its buffers).
class BemBody {
 public:
  /// `wetted`: mean wetted surface, z up, z = 0 the free surface, every vertex at z ≤ 0,
  /// no lid (as for solve_rankine_radiation). Internal and zero-area triangles skipped.
  /// `reference_point`: x_R, m, mesh frame. Throws std::invalid_argument listing every
  /// problem.
  BemBody(const Mesh& wetted, const Eigen::Vector3d& reference_point,
          const BemOptions& options = {});

  /// Radiation at ω (rad/s, > 0) and, for each heading β (rad), Froude–Krylov and
  /// diffraction forces; with `keep_source_strengths` also FrequencyResult::source_strength.
  /// Deterministic.
  FrequencyResult solve(double omega, std::span<const double> headings_rad = {},
                        bool keep_source_strengths = false) const;

  std::size_t panel_count() const { return body_count_; }  ///< body panels
  std::size_t lid_panel_count() const { return panels_.size() - body_count_; }
  const BemOptions& options() const { return options_; }
  const std::vector<SourcePanel>& panels() const { return panels_; }  ///< body, then lid
  const Eigen::Vector3d& reference_point() const { return reference_point_; }
  /// The Kochin function of a source distribution σ over panels() (body, then lid) at wave
  /// number K: H(θ) = Σ_k σ_k ∫_{T_k} e^{Kζ} e^{iK(ξ cos θ + η sin θ)} dS (3-point rule), so
  /// that far from the body the potential is φ ≈ −2πiK √(2/(πKR)) e^{−i(KR − π/4)} e^{Kz} H(θ)
  /// (the far field of G in green_function.hpp), θ the direction (cos θ, sin θ) of the
  /// field point. Unit: σ's times m².
  std::vector<std::complex<double>> kochin_function(const Eigen::VectorXcd& sigma, double K,
                                                    std::span<const double> theta_rad) const;

  /// True if the solve uses port–starboard symmetry (see above).
  bool symmetric() const { return !mirror_.empty(); }
  /// A low estimate of the plain method's first irregular frequency, rad/s: the first
  /// interior eigenvalue of a box of the waterline's length L and beam B and the body's
  /// draft T, K = k coth(kT), k = π √(1/L² + 1/B²) (ψ = 0 on the walls and bottom, the
  /// free-surface condition on top). The body's interior is smaller than the box, so its
  /// eigenvalues lie higher: hemisphere Ka 2.27 against 2.6, KNRM hull 3.2 against
  /// 3.45–3.6 rad/s (docs/bem.md). Infinity with the lid (removed) or with no waterline.
  double first_irregular_omega_estimate() const { return first_irregular_omega_; }

 private:
  BemOptions options_;
  Eigen::Vector3d reference_point_;
  std::vector<SourcePanel> panels_;  ///< body panels, then lid panels
  std::size_t body_count_ = 0;
  std::vector<double> curvature_;
  double length_scale_ = 0.0;
  double first_irregular_omega_ = 0.0;
  // The unknowns solved for: every panel, or the port half when symmetric (body panels
  // first, then lid panels); mirror_[k] is the mirror panel of k (empty: no symmetry).
  std::vector<Eigen::Index> rep_;
  Eigen::Index rep_body_ = 0;
  std::vector<Eigen::Index> mirror_;
  // Rankine parts (direct + rigid-wall image) per parity (0: symmetric or the full
  // system, 1: antisymmetric): normal velocity at every unknown's centroid (rows: rep_,
  // lid rows ∂/∂z), M x M, and potential at the body unknowns, M_body x M.
  Eigen::MatrixXd rankine_k_[2], rankine_p_[2];
  // Lid only: per body unknown, the 12-point rule over its panel if a lid panel lies near
  // it (see near_waterline_edge in the .cpp), else empty; its wave-part rows from those
  // lid panels are panel averages.
  std::vector<std::vector<std::pair<Eigen::Vector3d, double>>> edge_rule_;
  Eigen::MatrixXd normals_;  ///< N_body x 6 generalised normals
  Eigen::VectorXd area_;     ///< N_body
};

/// Solves at each ω on `threads` threads (one frequency per task, results in input order,
/// identical for any thread count).
std::vector<FrequencyResult> solve_frequencies(const BemBody& body, std::span<const double> omegas,
                                               std::span<const double> headings_rad,
                                               int threads = 1);

}  // namespace broach::radiation

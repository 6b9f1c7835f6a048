#pragma once
// The correction block: extra manoeuvring terms in the paper's non-dimensional form,
// added to the equations of motion (paper section 4: "injecting additional linearized
// manoeuvring coefficients"). Each term is (force, regressor, coefficient c):
//
//   X = 1/2 rho U^2 B L   c f      Y = 1/2 rho U^2 B L   c f
//   K = 1/2 rho U^2 B^2 L c f      N = 1/2 rho U^2 B L^2 c f
//
// with the regressor f one of
//   v'  r'  v'|v'|  r'|r'|  v'|r'|  r'|v'|  phi  phi|phi|  v'phi  u'  vdot'  rdot'  1
//   v' = v/U, r' = r L/U, u' = u/U - 1, vdot' = vdot L/U^2, rdot' = rdot L^2/U^2, phi in rad.
// L = Lpp, B = B_wl (prime_basis), U the instantaneous horizontal speed sqrt(u^2 + v^2)
// (or, with speed "reference", the run's reference speed U0).
//
// Names: "<F>_<r>" with F in {X, Y, K, N} and r in
//   v, r, vav (v'|v'|), rar (r'|r'|), var (v'|r'|), rav (r'|v'|), phi, phiaphi (phi|phi|),
//   vphi (v'phi),
//   u (u'), vdot, rdot, 0 (the constant 1)
// so "Y_v", "N_r", "Y_vav", "N_phi", "K_v", "Y_vdot", "N_rdot", "X_0" (resistance offset)
// are all terms; parse_term() maps a name to its term and rejects anything else.
//
// Guard at U -> 0: every term is evaluated as U^2 f multiplied out (U v, L U r, v|v|,
// L^2 r|r|, U^2 phi, U (u - U), ...), which is polynomial in (u, v, r, phi) and never
// divides by U. Forces therefore stay finite and vanish continuously at rest, and at any
// U > 0 they equal 1/2 rho U^2 B L c f to round-off.
//
// Acceleration terms (vdot', rdot') cannot be forces: the accelerations are not known
// inside a force evaluation. They become a constant 6x6 added-mass contribution that the
// solver adds to its mass matrix: a force F_i = k vdot on the right-hand side is
// A_i,v = -k on the left-hand side (U^2 vdot' = L vdot, so k = scale_i L c; for rdot',
// k = scale_i L^2 c). added_mass_b() returns that matrix (body axes, about G, rows and
// columns u v w p q r).
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solver/case.hpp"
#include "solver/craft_geometry.hpp"
#include "solver/forces/force_model.hpp"

namespace broach {

class JsonReader;

/// Which speed U makes the primes: the instantaneous horizontal speed (default) or the
/// run's reference speed ForceInput::reference_speed_mps.
enum class SpeedBasis { instantaneous, reference };

/// sqrt(u^2 + v^2) of the body velocity (m/s).
double horizontal_speed(const MotionState& s);

/// The paper's non-dimensionalisation (nomenclature of the reference paper).
struct PrimeBasis {
  double rho_kg_m3 = 1025;
  double L_m = 1;  ///< Lpp
  double B_m = 1;  ///< B_wl at rest
  SpeedBasis speed = SpeedBasis::instantaneous;

  double force_scale() const { return 0.5 * rho_kg_m3 * B_m * L_m; }       ///< X, Y per U^2
  double roll_scale() const { return 0.5 * rho_kg_m3 * B_m * B_m * L_m; }  ///< K per U^2
  double yaw_scale() const { return 0.5 * rho_kg_m3 * B_m * L_m * L_m; }   ///< N per U^2
  double speed_of(const ForceInput& in) const;
};

/// L = Lpp, B = B_wl of the craft at rest, rho of the environment.
PrimeBasis prime_basis(const CraftGeometry& g, const Environment& env,
                       SpeedBasis speed = SpeedBasis::instantaneous);

enum class CorrectionDof { X, Y, K, N };
enum class Regressor {
  v, r, v_abs_v, r_abs_r, v_abs_r, r_abs_v, phi, phi_abs_phi, v_phi, u, vdot, rdot, one
};

std::string_view dof_name(CorrectionDof d);        ///< "X", "Y", "K", "N"
std::string_view regressor_spelling(Regressor r);  ///< "v'", "v'|v'|", "vdot'", "1", ...
std::string_view regressor_suffix(Regressor r);    ///< "v", "vav", "vdot", "0", ...
bool is_acceleration(Regressor r);
/// "Y_v", "N_vav", "X_0", ...
std::string canonical_name(CorrectionDof d, Regressor r);
/// Every canonical name, in a fixed order (X_v ... N_0).
const std::vector<std::string>& correction_names();

struct CorrectionTerm {
  CorrectionDof dof = CorrectionDof::Y;
  Regressor regressor = Regressor::v;
  double coefficient = 0;  ///< c, in the paper's primes
  std::string name() const { return canonical_name(dof, regressor); }
};

/// The term a canonical name stands for, or nullopt for an unknown name.
std::optional<CorrectionTerm> find_term(std::string_view name, double value);
/// As find_term, but throws InputError(where, message listing the valid names).
CorrectionTerm parse_term(std::string_view name, double value, const std::string& where = "name");

/// Regressor value f from the primes (v', r', phi rad, u'); accelerations from vdot', rdot'.
/// For the model-gap workflow's design matrices, which work in primes throughout.
double regressor_value(Regressor r, double v_p, double r_p, double phi_rad, double u_p,
                       double vdot_p = 0, double rdot_p = 0);

struct CorrectionsConfig {
  std::vector<CorrectionTerm> terms;  ///< summed when a term appears twice
  std::string file;                   ///< optional corrections file, relative to the case folder
  SpeedBasis speed = SpeedBasis::instantaneous;
  /// Added to the resistance model's form factor k of (1 + k) R_F (the model-gap
  /// workflow's "form-factor" effect); k + delta must stay in [0, 1].
  double form_factor_k_delta = 0;
};

/// The case section:
///   { "speed": "instantaneous"|"reference",
///     "terms": [ {"name": "Y_v", "value": -0.01},
///                {"force": "N", "regressor": "phi", "coefficient": 0.002} ],
///     "form_factor_k_delta": 0.05,
///     "file": "corrections.json" }
/// Every issue recorded with its JSON path; unknown keys and names rejected.
CorrectionsConfig parse_corrections_config(JsonReader& r);

/// A corrections file: the model-gap workflow's output, picked up by `broach run` and
/// `broach sweep` through the case's "corrections": {"file": ...}.
struct CorrectionsFile {
  std::vector<CorrectionTerm> terms;
  double form_factor_k_delta = 0;  ///< added to resistance.form_factor_k
};

/// Reads { "terms": [ {"name": "Y_v", "value": -0.01, "stderr": 0.001}, ...],
///         "form_factor_k_delta": 0.05, "form_factor_k_delta_stderr": 0.01 }
/// ("stderr", the delta's stderr and a top-level "description" are accepted and ignored).
/// Throws InputError with every issue, each located as "<file>: /terms/2/name".
CorrectionsFile load_corrections_file(const std::filesystem::path& path);

/// The file format load_corrections_file reads, as JSON (the model-gap workflow's output).
nlohmann::json corrections_json(const CorrectionsFile& f, const std::string& description = "");
/// Writes corrections_json(f, description) to `path`, whole (write_file_atomically): an old
/// file there is replaced only once the new one is complete.
void save_corrections_file(const std::filesystem::path& path, const CorrectionsFile& f,
                           const std::string& description = "");

/// cfg with the terms of cfg.file (resolved against case_dir) appended and its form-factor
/// change added; cfg unchanged if no file is named.
CorrectionsConfig with_file_terms(CorrectionsConfig cfg, const std::filesystem::path& case_dir);

/// The correction block as a force model ("corrections").
class Corrections final : public ForceModel {
 public:
  Corrections(const CorrectionsConfig& cfg, const CraftGeometry& g, const Environment& env);
  Corrections(const CorrectionsConfig& cfg, const PrimeBasis& basis);
  std::string_view name() const override { return "corrections"; }
  Wrench evaluate(const ForceInput& in, ForceWorkspace* ws) const override;
  /// Added mass from the vdot'/rdot' terms (zero if none); the solver adds it to M + A.
  const Matrix6d& added_mass_b() const { return added_mass_; }
  /// The velocity and angle terms, duplicates summed (acceleration terms excluded).
  const std::vector<CorrectionTerm>& force_terms() const { return force_terms_; }
  const PrimeBasis& basis() const { return basis_; }

  /// The wrench of one term for a state (exact form, no division by U); acceleration
  /// terms give zero here (they live in added_mass_b()).
  static Wrench term_wrench(const CorrectionTerm& t, const PrimeBasis& b, const ForceInput& in);

 private:
  PrimeBasis basis_;
  std::vector<CorrectionTerm> force_terms_;
  Matrix6d added_mass_ = Matrix6d::Zero();
};

}  // namespace broach

#pragma once
// Virtual captive tests on broach's model, mirroring the paper's experiments (section 3-4):
// calm-water resistance, trim and sinkage; steady drift (optionally heeled); static heel at
// speed; forced sway and forced yaw oscillation (PMM).
//
// What a captive "measurement" is (docs/model-gap.md, "The captive measurement"):
//   The craft is towed at the speed U = Fr sqrt(g Lpp) on a straight course in calm water,
//   jets off (setting 0, so the water-jet model gives no force), with sway, yaw, heel and
//   their rates prescribed and heave and pitch free (static equilibrium, solve_equilibrium).
//   The measured wrench is
//       F = W_total(s) - W_tare(phi) - A nudot
//   W_total the sum of every force model's wrench and gravity at the captive state s;
//   W_tare the same sum at zero speed, same heel, heave and pitch at their hydrostatic
//   equilibrium (the dynamometer's zero-speed tare: it removes the hydrostatic restoring
//   moment and the weight); -A nudot the reaction of the constant added mass A
//   (craft().body.added_mass_b, the correction block's vdot'/rdot' terms included) to the
//   prescribed body accelerations. The rig's radiation is memoryless (the
//   constant model: a case with the default convolution radiation is measured with
//   "radiation": {"model": "constant"}), so the quasi-steady evaluation at each phase of
//   an oscillation is exact for the model. (With the convolution model's A-infinity block
//   the hidden-effect checks of tests/gap leave a systematic gap of several noise units:
//   heel coupling 6.3 at 0.2 % noise; not yet explained.)
//   Forces are reported in the paper's primes with the towing speed U.
//   Oscillations: first harmonic F = F_a sin(omega t + phase) of the samples at 24 equally
//   spaced phases, by least squares over one period; the motion is y = a sin(omega t)
//   (sway, a in m) or psi = psi_a sin(omega t) (yaw, psi_a in degrees, pure yaw: the
//   velocity of G stays along the body x axis).
//   Calm water: calm_water_equilibrium() (jets on, thrust = resistance), as `broach calm`.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gap/measured_data.hpp"
#include "solver/case.hpp"
#include "solver/craft_builder.hpp"
#include "solver/forces/corrections.hpp"

namespace broach::gap {

/// The states one point was measured at: one for a steady test, one per phase for an
/// oscillation. The design matrix of the fit evaluates each correction term on them.
struct PointKinematics {
  std::vector<MotionState> states;
  std::vector<Vector6d> nudot_b;   ///< prescribed body accelerations at each state
  std::vector<double> phase_rad;   ///< omega t of each sample (oscillations)
  double U_mps = 0;                ///< towing speed
};

struct CaptivePoint {
  std::vector<double> values;  ///< as value_columns(type)
  PointKinematics kinematics;
  bool converged = true;
};

/// Number of phases per period of an oscillation.
constexpr int kOscillationSamples = 24;

/// One variant of a case, built once, with extra correction terms and a form-factor change
/// that can be set between measurements (the model-gap workflow's "corrected model").
/// Not for use by two threads at once.
class CaptiveRig {
 public:
  /// `build`: the mesh resolution and where the panel-method results come from.
  CaptiveRig(const Case& c, const std::string& variant, const BuildOptions& build = {});
  CaptiveRig(const CaptiveRig&) = delete;
  CaptiveRig& operator=(const CaptiveRig&) = delete;

  /// Terms added on top of the case's own correction block (replaces earlier extras).
  void set_extra_terms(const std::vector<CorrectionTerm>& terms);
  const std::vector<CorrectionTerm>& extra_terms() const { return extra_; }
  /// Form factor k of the resistance model: the case's value plus dk.
  void set_form_factor_delta(double dk);
  double form_factor_delta() const { return dk_; }
  double base_form_factor() const { return base_resistance_k_; }

  const PrimeBasis& basis() const { return basis_; }
  /// The case's craft as built (geometry, mesh, models before the rig's changes).
  const BuiltCraft& built() const { return *built_; }
  /// The craft the rig measures: the built one with the extra terms and form factor.
  const Craft& craft() const { return *craft_; }
  double speed_of(double Fr) const;

  /// One point: `inputs` as input_columns(type). Throws std::runtime_error if the
  /// equilibrium is not found.
  CaptivePoint measure(TestType type, const std::vector<double>& inputs) const;
  /// The same prescribed points as `prescribed`, values computed by the model (no
  /// uncertainty); `kin` (optional) receives each point's kinematics.
  TestTable measure_table(const TestTable& prescribed, std::vector<PointKinematics>* kin = nullptr) const;

 private:
  Wrench tare(double phi_rad) const;
  void remake();  ///< craft_ from built_ with the current extra terms and form factor
  std::unique_ptr<BuiltCraft> built_;
  std::unique_ptr<const Craft> craft_;
  PrimeBasis basis_;
  SpeedBasis speed_basis_ = SpeedBasis::instantaneous;
  std::vector<CorrectionTerm> extra_;
  double dk_ = 0, base_resistance_k_ = 0;
  ResistanceConfig resistance_config_;  ///< the case's section, before any form-factor change
  Environment env_;
  double z_rest_ = 0, trim_rest_ = 0;
};

/// First harmonic of samples f_k at phases tau_k: f ~ f0 + s sin(tau) + c cos(tau) by
/// least squares; returns (s, c).
std::pair<double, double> first_harmonic(const std::vector<double>& tau, const std::vector<double>& f);

/// Reproducible measurement noise (docs/measured-data.md): for each measured quantity q of
/// the table, sigma_q = rel * RMS of q over the table's points; each value gets
/// sigma_q * n, n standard normal by Box-Muller from std::mt19937_64(seed). For the
/// oscillations the noise is added to the in-phase and quadrature parts of each force
/// (sigma = rel * RMS amplitude, isotropic), and the phase uncertainty is sigma/amplitude.
/// The uncertainty columns are set to sigma.
void add_noise(TestTable& t, double rel, std::uint64_t seed);

/// The fitted observables of a point: the values themselves, except for an oscillation,
/// whose (amplitude, phase) pairs become the in-phase and quadrature parts
/// (A cos(phase), A sin(phase)), which are linear in the correction coefficients.
std::vector<std::string> observable_names(TestType t);
std::vector<double> observables(TestType t, const std::vector<double>& values);
/// One standard deviation of each observable from the value uncertainties `unc` (all
/// known: see fill_default_uncertainty). An oscillation's in-phase and quadrature parts
/// take sigma^2 = (cos(ph) s_A)^2 + (A sin(ph) s_ph)^2 and (sin(ph) s_A)^2 + (A cos(ph) s_ph)^2.
std::vector<double> observable_sigmas(TestType t, const std::vector<double>& values,
                                      const std::vector<double>& unc);
/// The documented default where a file gives no uncertainty (docs/measured-data.md):
/// sigma_q = rel * RMS of q over the table's points (floor 1e-9 of the quantity's unit);
/// an oscillation's phase uncertainty is sigma_A / A (in degrees). A column that needs the
/// default but is zero at every point, or whose RMS is not finite, is refused
/// (InputError naming the file and the column: give <column>_unc).
void fill_default_uncertainty(TestTable& t, double rel);
/// RMS of each value column over the points.
std::vector<double> column_rms(const TestTable& t);

}  // namespace broach::gap

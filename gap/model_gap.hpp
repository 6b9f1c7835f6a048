#pragma once
// The model-gap workflow (paper section 4; docs/model-gap.md): reproduce every measured
// test with the current model, find where model and data disagree, name the missing effect
// from a library of candidate physical effects, fit it, and show the gap shrink on the data
// it fitted and on held-out test types.
//
// Gap measure (the same before and after): g = sqrt(mean z^2) over the observables of the
// points concerned, z = (measured - computed) / sigma, sigma the measurement uncertainty
// (the *_unc column or the documented default). g ~ 1 when the model agrees with the data
// within their uncertainty; g >> 1 when something is missing.
//
// Fit: every candidate term enters the observables linearly, so the change of the
// computed observables is J c, J the design matrix (one column per term):
//   - correction terms in the restrained tests: the term's own prime wrench on the
//     measured kinematics (Corrections::term_wrench with c = 1; the acceleration terms'
//     -A_term nudot), and for an oscillation its first harmonic - exact for the model;
//   - the form factor k, and every term in the free-running calm-water test (where a
//     force shifts thrust, trim and sinkage): a forward difference of the full captive
//     test.
// Weighted least squares c = (J^T W J)^-1 J^T W r, W = diag(1/sigma^2), r the residual;
// stderr = sqrt(diag((J^T W J)^-1)) times max(1, sqrt(chi^2/(n-p))).
// Selection: BIC = chi^2 + p ln n over the empty set, every effect and every pair of
// effects; a set is admissible only if each of its effects lowers chi^2 by at least
// `min_delta_chi2` (default 25, a five-sigma requirement on one parameter) against the
// same set without it, and its normal matrix is well conditioned. The admissible set of
// least BIC wins; the empty set is always admissible, so an effect is named only when
// the data support it. The winner is then refined by one Gauss-Newton step (re-run with
// the fitted values, refit the remaining residual) to absorb the small nonlinearity of
// the numerical columns.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gap/captive.hpp"
#include "gap/measured_data.hpp"

namespace broach::gap {

/// A candidate physical effect: a named set of parameters (correction-block term names,
/// or "k" for the form factor of the friction resistance).
/// The parameter of the form-factor effect: a change of k in (1 + k) R_F, not a
/// correction term of the manoeuvring model.
inline constexpr const char* kFormFactorParameter = "k";

struct Effect {
  std::string name;
  std::vector<std::string> parameters;
  std::string meaning;
};
const std::vector<Effect>& effect_library();
const Effect* find_effect(const std::string& name);

struct GapOptions {
  std::vector<TestType> holdout;  ///< test types left out of the fit (the gap is still shown)
  double default_unc_rel = 0.02;  ///< default uncertainty: this fraction of the quantity's RMS
  double min_delta_chi2 = 25;     ///< significance an effect must reach to be named
  int max_effects = 2;            ///< sets up to this many effects are compared
  std::vector<std::string> effects;  ///< restrict the library to these (empty: all)
};

struct Observation {
  TestType type{};
  std::size_t table = 0, point = 0, index = 0;  ///< index within the point's observables
  std::string quantity;
  double measured = 0, sigma = 1, before = 0, after = 0;
  bool heldout = false;
};

struct GapMeasure {
  double g = 0;  ///< sqrt(mean z^2)
  int n = 0;
  /// "<test type>/<observable>" -> {g, mean z, trend slope of z per unit of the test's
  /// abscissa, its t value}
  struct Part {
    double g = 0, mean_z = 0, slope = 0, slope_t = 0;
    int n = 0;
    std::string abscissa;
  };
  std::map<std::string, Part> parts;
};

struct FittedParameter {
  std::string name;
  double value = 0, stderr = 0;
};
struct NamedEffect {
  std::string name;
  std::vector<FittedParameter> parameters;
  double delta_chi2 = 0;  ///< chi^2 rise when it is dropped from the winning set
};
struct CandidateScore {
  std::vector<std::string> effects;
  int parameters = 0;
  double chi2 = 0, bic = 0;
  bool admissible = false;
  std::string note;
};

struct GapResult {
  std::vector<TestTable> measured;   ///< with every uncertainty filled in
  std::vector<TestTable> before, after;
  std::vector<Observation> observations;
  GapMeasure gap_before, gap_after, heldout_before, heldout_after;
  std::vector<NamedEffect> effects;  ///< the winner (empty: nothing named)
  std::vector<CandidateScore> candidates;  ///< every set compared, best BIC first
  std::vector<CorrectionTerm> correction_terms;  ///< the winner's correction-block terms
  double form_factor_delta = 0;
  std::vector<std::string> notes;    ///< e.g. effects not observable in these tests
  int fitted_points = 0;
};

/// Runs steps (a)-(e) on the rig (which is left with the extras it had on entry).
GapResult run_gap(CaptiveRig& rig, std::vector<TestTable> measured, const GapOptions& opt);

/// Heel-coupling suppression (paper Figure 10): Y_phi, Y_phiaphi, N_phi, N_phiaphi (in that
/// order) fitted by least squares to minus the model's own heel response Y'(phi), N'(phi)
/// at Fr over `phi_deg`.
std::vector<CorrectionTerm> heel_coupling_suppression(const CaptiveRig& rig, double Fr,
                                                      const std::vector<double>& phi_deg);

}  // namespace broach::gap

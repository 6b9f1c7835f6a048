#pragma once
// What the classifier needs to know about one run of a sweep, from the store alone (the
// run's grid point and the case text stored with the results), never from the solver.
//
//   wave length   λ  = (λ/L) · Lpp
//   celerity      c  = sqrt(g λ / 2π)          deep-water Airy wave (solver/waves/regular_wave.hpp)
//   calm speed    U0 = Fr · sqrt(g Lpp)        the run starts from the calm-water speed of its Fr
//   U0 = c  ⇔  Fr = sqrt((λ/L) / 2π)          the dotted line of Figures 11, 12, 15 and 16
#include <string>

#include "classify/params.hpp"

namespace broach::postproc {

/// The few numbers of a case the classifier needs, read from its JSON text.
struct CaseConstants {
  double Lpp_m = 0.0;            ///< /hull/Lpp_m (required, > 0)
  double g_m_s2 = 9.81;          ///< /environment/g_m_s2 (default 9.81)
  double nozzle_max_deg = 23.0;  ///< /autopilot/max_deflection_deg (default 23, Table 4)
};
/// InputError naming the JSON path if the text is not JSON or Lpp is missing or ≤ 0.
CaseConstants case_constants(const std::string& case_text, const std::string& source = "case");

double wave_celerity_mps(double lambda_over_L, const CaseConstants& c);
double calm_speed_mps(double Fr, const CaseConstants& c);
/// The Froude number at which the calm-water speed equals the wave celerity,
/// Fr = sqrt((λ/L) / 2π): independent of Lpp and g.
double celerity_froude(double lambda_over_L);
/// Its inverse: the wave length whose celerity is the calm-water speed, λ/L = 2π Fr².
double celerity_lambda_over_L(double Fr);

/// ClassifyParams of one run: `thresholds` (every tolerance) with c, U0, χ_set = the run's
/// heading, δmax from the case and λ (for the encounter count) filled in.
classify::ClassifyParams run_params(const classify::ClassifyParams& thresholds,
                                    const CaseConstants& c, double Fr, double lambda_over_L,
                                    double heading_deg);

}  // namespace broach::postproc

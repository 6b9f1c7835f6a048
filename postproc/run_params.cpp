#include "postproc/run_params.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "solver/case.hpp"
#include "solver/control/autopilot.hpp"
#include "solver/input_error.hpp"

namespace broach::postproc {

CaseConstants case_constants(const std::string& case_text, const std::string& source) {
  CaseConstants c;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(case_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("the stored case is not JSON: ") + e.what());
  }
  InputIssues issues;
  const auto number = [&](const char* pointer, double fallback, bool required) {
    const nlohmann::json::json_pointer p(pointer);
    if (!j.contains(p)) {
      if (required) issues.add(source + " " + pointer, "missing");
      return fallback;
    }
    if (!j.at(p).is_number()) {
      issues.add(source + " " + pointer, "expected a number");
      return fallback;
    }
    return j.at(p).get<double>();
  };
  c.Lpp_m = number("/hull/Lpp_m", 0.0, true);
  // The case's own defaults where a key is absent (solver/case.hpp, solver/control/autopilot.hpp).
  c.g_m_s2 = number("/environment/g_m_s2", Environment{}.g_m_s2, false);
  c.nozzle_max_deg = number("/autopilot/max_deflection_deg", kTable4MaxDeflectionDeg, false);
  if (issues.empty() && !(c.Lpp_m > 0)) issues.add(source + " /hull/Lpp_m", "must be > 0");
  if (issues.empty() && !(c.g_m_s2 > 0)) issues.add(source + " /environment/g_m_s2", "must be > 0");
  if (issues.empty() && !(c.nozzle_max_deg > 0 && c.nozzle_max_deg <= 90))
    issues.add(source + " /autopilot/max_deflection_deg", "must be in (0, 90]");
  issues.throw_if_any();
  return c;
}

double wave_celerity_mps(double lambda_over_L, const CaseConstants& c) {
  constexpr double two_pi = 2.0 * classify::kPi;
  return std::sqrt(c.g_m_s2 * lambda_over_L * c.Lpp_m / two_pi);
}

double calm_speed_mps(double Fr, const CaseConstants& c) {
  return Fr * std::sqrt(c.g_m_s2 * c.Lpp_m);
}

double celerity_froude(double lambda_over_L) {
  return std::sqrt(lambda_over_L / (2.0 * classify::kPi));
}

double celerity_lambda_over_L(double Fr) { return 2.0 * classify::kPi * Fr * Fr; }

classify::ClassifyParams run_params(const classify::ClassifyParams& thresholds,
                                    const CaseConstants& c, double Fr, double lambda_over_L,
                                    double heading_deg) {
  classify::ClassifyParams p = thresholds;
  p.celerity_mps = wave_celerity_mps(lambda_over_L, c);
  p.calm_speed_mps = calm_speed_mps(Fr, c);
  p.heading_setpoint_rad = classify::deg_to_rad(heading_deg);
  p.nozzle_max_rad = classify::deg_to_rad(c.nozzle_max_deg);
  p.wavelength_m = lambda_over_L * c.Lpp_m;
  return p;
}

}  // namespace broach::postproc

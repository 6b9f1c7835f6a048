#include "solver/forces/roll_damping.hpp"

#include <cmath>
#include <numbers>

#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double pi = std::numbers::pi;

// C_M of the station nearest midship: area / (waterline beam * draft); 0 if it is dry.
double midship_coefficient(const CraftGeometry& g) {
  const double x_mid = g.x_ap_b_m + 0.5 * g.Lpp_m;
  const StationSummary* best = nullptr;
  for (const auto& s : g.stations)
    if (!best || std::abs(s.x_b_m - x_mid) < std::abs(best->x_b_m - x_mid)) best = &s;
  if (!best || best->draft_m <= 0 || best->half_breadth_m <= 0) return 0;
  return best->area_m2 / (2 * best->half_breadth_m * best->draft_m);
}

double kappa_of(double CM) {
  if (CM <= 0.92) return 0.0;
  if (CM <= 0.97) return 0.1;
  return 0.3;
}
}  // namespace

RollDampingConfig parse_roll_damping_config(JsonReader& r) {
  RollDampingConfig c;
  if (!r.ok()) return c;
  c.linear_fraction = r.number_or("linear_fraction", c.linear_fraction, {.min = 0, .max = 1});
  c.quadratic_fraction =
      r.number_or("quadratic_fraction", c.quadratic_fraction, {.min = 0, .max = 1});
  c.quadratic_reference_amplitude_deg =
      r.number_or("quadratic_reference_amplitude_deg", c.quadratic_reference_amplitude_deg,
                  {.min = 0, .max = 90, .min_exclusive = true});
  c.lift_factor = r.number_or("lift_factor", c.lift_factor, {.min = 0, .max = 5});
  if (r.has("B1_Nms_rad")) c.B1_Nms_rad = r.number("B1_Nms_rad", {.min = 0});
  if (r.has("B2_Nms2_rad2")) c.B2_Nms2_rad2 = r.number("B2_Nms2_rad2", {.min = 0});
  r.reject_unknown();
  return c;
}

double ikeda_lift_damping_per_speed(double rho, double L, double B, double d, double OG,
                                    double CM) {
  const double lO = 0.3 * d, lR = 0.5 * d;
  const double kN = 2 * pi * d / L + kappa_of(CM) * (4.1 * B / L - 0.045);
  return 0.5 * rho * (L * d) * kN * lO * lR * (1 - 1.4 * OG / lR + 0.7 * OG * OG / (lO * lR));
}

RollDamping::RollDamping(const RollDampingConfig& cfg, const CraftGeometry& g,
                         const Environment& env, double roll_inertia_kgm2) {
  const double C44 = env.rho_kg_m3 * env.g_m_s2 * g.volume_m3 * std::max(0.0, g.rest.GM_T_m);
  const double I44 = std::max(0.0, roll_inertia_kgm2);
  k_.critical = 2 * std::sqrt(C44 * I44);
  k_.B1 = cfg.B1_Nms_rad >= 0 ? cfg.B1_Nms_rad : cfg.linear_fraction * k_.critical;
  const double phi_ref = cfg.quadratic_reference_amplitude_deg * pi / 180.0;
  k_.B2 =
      cfg.B2_Nms2_rad2 >= 0 ? cfg.B2_Nms2_rad2 : 0.75 * pi * cfg.quadratic_fraction * I44 / phi_ref;
  k_.midship_coefficient = midship_coefficient(g);
  k_.kappa = kappa_of(k_.midship_coefficient);
  const double OG = -g.zG_above_water_m;  // depth of G below the waterline
  k_.BL_per_speed =
      cfg.lift_factor * ikeda_lift_damping_per_speed(env.rho_kg_m3, g.Lpp_m, g.B_wl_m, g.T_m, OG,
                                                     k_.midship_coefficient);
}

Wrench RollDamping::evaluate(const ForceInput& in, ForceWorkspace*) const {
  const double p = in.state->omega_b.x();
  const double U = horizontal_speed(*in.state);
  Wrench w;
  w.moment_b.x() = -(k_.B1 + k_.BL_per_speed * U) * p - k_.B2 * std::abs(p) * p;
  return w;
}

}  // namespace broach

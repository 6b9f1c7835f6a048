#include "solver/forces/skeg_lift.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
}  // namespace

SkegLiftConfig parse_skeg_lift_config(JsonReader& r) {
  SkegLiftConfig c;
  if (!r.ok()) return c;
  const std::string f =
      r.choice_or("lift_slope", "whicker_fehlner", {"whicker_fehlner", "helmbold", "jones"});
  c.formula = f == "helmbold" ? LiftSlopeFormula::helmbold
              : f == "jones"  ? LiftSlopeFormula::jones
                              : LiftSlopeFormula::whicker_fehlner;
  c.aspect_ratio_factor =
      r.number_or("aspect_ratio_factor", c.aspect_ratio_factor, {.min = 1, .max = 2});
  c.sweep_deg = r.number_or("sweep_deg", c.sweep_deg, {.min = 0, .max = 80, .max_exclusive = true});
  c.stall_angle_deg = r.number_or("stall_angle_deg", c.stall_angle_deg,
                                  {.min = 0, .max = 90, .min_exclusive = true});
  c.inflow_factor = r.number_or("inflow_factor", c.inflow_factor, {.min = 0, .max = 2});
  r.reject_unknown();
  return c;
}

double lift_slope_whicker_fehlner(double A, double sweep) {
  const double c = std::cos(sweep);
  return 1.8 * pi * A / (c * std::sqrt(A * A / (c * c * c * c) + 4.0) + 1.8);
}
double lift_slope_helmbold(double A) { return 2 * pi * A / (std::sqrt(A * A + 4.0) + 2.0); }
double lift_slope_jones(double A) { return 0.5 * pi * A; }
double lift_slope(LiftSlopeFormula f, double A, double sweep) {
  switch (f) {
    case LiftSlopeFormula::whicker_fehlner:
      return lift_slope_whicker_fehlner(A, sweep);
    case LiftSlopeFormula::helmbold:
      return lift_slope_helmbold(A);
    case LiftSlopeFormula::jones:
      return lift_slope_jones(A);
  }
  return 0;
}

SkegLift::SkegLift(const SkegLiftConfig& cfg, const CraftGeometry& g, const Environment& env)
    : cfg_(cfg), rho_(env.rho_kg_m3), stall_rad_(cfg.stall_angle_deg * deg) {
  for (const auto& s : g.skegs) {
    if (s.area_m2 <= 0 || s.span_m <= 0) continue;
    Fin f;
    f.position_b = {s.x_quarter_chord_b_m, s.y_b_m, s.z_mid_span_b_m};
    f.area_m2 = s.area_m2;
    f.aspect_ratio = cfg.aspect_ratio_factor * s.span_m * s.span_m / s.area_m2;
    f.slope_per_rad = lift_slope(cfg.formula, f.aspect_ratio, cfg.sweep_deg * deg);
    fins_.push_back(f);
  }
}

Wrench SkegLift::evaluate(const ForceInput& in, ForceWorkspace*) const {
  const Eigen::Vector3d& vel = in.state->velocity_b;
  const Eigen::Vector3d& om = in.state->omega_b;
  Wrench w;
  for (const auto& f : fins_) {
    const double x = f.position_b.x(), y = f.position_b.y(), z = f.position_b.z();
    const double us = vel.x() - om.z() * y;
    const double vs = cfg_.inflow_factor * (vel.y() + om.z() * x - om.x() * z);
    const double alpha = std::clamp(std::atan2(vs, std::abs(us)), -stall_rad_, stall_rad_);
    const double Y = -0.5 * rho_ * (us * us + vs * vs) * f.area_m2 * f.slope_per_rad * alpha;
    w.force_b.y() += Y;
    w.moment_b.x() += -z * Y;
    w.moment_b.z() += x * Y;
  }
  return w;
}

}  // namespace broach

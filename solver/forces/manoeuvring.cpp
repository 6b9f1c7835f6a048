#include "solver/forces/manoeuvring.hpp"

#include <cmath>
#include <numbers>

#include "solver/core/json_reader.hpp"

namespace broach {

ManoeuvringConfig parse_manoeuvring_config(JsonReader& r) {
  ManoeuvringConfig c;
  if (!r.ok()) return c;
  if (r.choice_or("source", "clarke1983", {"clarke1983", "slender_body"}) == "slender_body") {
    c.source = HullLateralSource::slender_body;
    c.wave_terms = r.boolean_or("wave_terms", c.wave_terms);
    r.reject_unknown();
    return c;
  }
  c.apply_added_mass = r.boolean_or("apply_added_mass", c.apply_added_mass);
  c.lateral_centre_depth_over_T = r.number_or("lateral_centre_depth_over_T",
                                              c.lateral_centre_depth_over_T, {.min = 0, .max = 2});
  const std::string speed = r.choice_or("speed", "instantaneous", {"instantaneous", "reference"});
  c.speed = speed == "reference" ? SpeedBasis::reference : SpeedBasis::instantaneous;
  r.reject_unknown();
  return c;
}

ClarkeDerivatives clarke_1983(double L, double B, double T, double CB) {
  const double S = std::numbers::pi * (T / L) * (T / L);
  const double BT = B / T, BL = B / L, TL = T / L;
  ClarkeDerivatives c;
  c.Yv = -S * (1 + 0.40 * CB * BT);
  c.Yr = -S * (-0.5 + 2.2 * BL - 0.080 * BT);
  c.Nv = -S * (0.5 + 2.4 * TL);
  c.Nr = -S * (0.25 + 0.039 * BT - 0.56 * BL);
  c.Yvdot = -S * (1 + 0.16 * CB * BT - 5.1 * BL * BL);
  c.Yrdot = -S * (0.67 * BL - 0.0033 * BT * BT);
  c.Nvdot = -S * (1.1 * BL - 0.041 * BT);
  c.Nrdot = -S * (1.0 / 12.0 + 0.017 * CB * BT - 0.33 * BL);
  return c;
}

HullDerivatives to_paper_primes(const ClarkeDerivatives& c, double L, double B, double x_ref,
                                double z_cp) {
  // Clarke's primes use L^2 (forces) and L^3 (moments); the paper's B L and B L^2: the
  // ratio is L/B for every derivative, velocity and acceleration alike.
  const double f = L / B;
  const double xi = x_ref / L;  // origin shift in the primes (r' = r L/U)
  // Velocity at Clarke's origin: v_O = v + x_ref r. Moment about G: N_G = N_O + x_ref Y.
  auto shift = [xi](double Yv, double Yr, double Nv, double Nr, double& Yr_G, double& Nv_G,
                    double& Nr_G) {
    Yr_G = Yr + xi * Yv;
    Nv_G = Nv + xi * Yv;
    Nr_G = Nr + xi * (Yr + Nv) + xi * xi * Yv;
  };
  HullDerivatives d;
  d.Yv = f * c.Yv;
  shift(f * c.Yv, f * c.Yr, f * c.Nv, f * c.Nr, d.Yr, d.Nv, d.Nr);
  d.Yvdot = f * c.Yvdot;
  shift(f * c.Yvdot, f * c.Yrdot, f * c.Nvdot, f * c.Nrdot, d.Yrdot, d.Nvdot, d.Nrdot);
  // K = -z_cp Y; K' = K/(1/2 rho U^2 B^2 L), Y' per B L: K' = -(z_cp/B) Y'.
  const double zb = z_cp / B;
  d.Kv = -zb * d.Yv;
  d.Kr = -zb * d.Yr;
  d.Kvdot = -zb * d.Yvdot;
  d.Krdot = -zb * d.Yrdot;
  return d;
}

Manoeuvring::Manoeuvring(const ManoeuvringConfig& cfg, const CraftGeometry& g,
                         const Environment& env)
    : cfg_(cfg), basis_(prime_basis(g, env, cfg.speed)) {
  const double L = g.Lpp_m, B = g.B_wl_m;
  clarke_ = clarke_1983(L, B, g.T_m, g.block_coefficient);
  const double x_mid = g.x_ap_b_m + 0.5 * g.Lpp_m;
  z_cp_ = g.zG_above_water_m + cfg.lateral_centre_depth_over_T * g.T_m;
  d_ = to_paper_primes(clarke_, L, B, x_mid, z_cp_);
  // F_i = k xdot on the right  ->  A(i, j) = -k on the left.
  const double sY = basis_.force_scale(), sK = basis_.roll_scale(), sN = basis_.yaw_scale();
  Matrix6d& A = regression_added_mass_;
  A(1, 1) = -sY * L * d_.Yvdot;
  A(1, 5) = -sY * L * L * d_.Yrdot;
  A(5, 1) = -sN * L * d_.Nvdot;
  A(5, 5) = -sN * L * L * d_.Nrdot;
  A(3, 1) = -sK * L * d_.Kvdot;
  A(3, 5) = -sK * L * L * d_.Krdot;
}

Matrix6d Manoeuvring::added_mass_b() const {
  return cfg_.apply_added_mass ? regression_added_mass_ : Matrix6d::Zero();
}

Wrench Manoeuvring::evaluate(const ForceInput& in, ForceWorkspace*) const {
  const double U = basis_.speed_of(in);
  const double v = in.state->velocity_b.y(), r = in.state->omega_b.z();
  const double L = basis_.L_m;
  // 1/2 rho U^2 (scale) (D_v v/U + D_r r L/U) = (scale) U (D_v v + D_r L r)
  Wrench w;
  w.force_b.y() = basis_.force_scale() * U * (d_.Yv * v + d_.Yr * L * r);
  w.moment_b.x() = basis_.roll_scale() * U * (d_.Kv * v + d_.Kr * L * r);
  w.moment_b.z() = basis_.yaw_scale() * U * (d_.Nv * v + d_.Nr * L * r);
  return w;
}

}  // namespace broach

// Calm-water resistance: ITTC 1957 friction, Holtrop's residuary resistance against the
// published worked example, the measured-table option, signs and the polynomial fit.
#include "solver/forces/resistance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

namespace broach {
namespace {

// A hand-made geometry with the KNRM Concept 2 particulars of Table 1 (Lpp 18.5 m,
// T 1.17 m, 39.9 t, S 78.6 m^2) and assumed waterline beam, sections and transom.
CraftGeometry knrm_like() {
  CraftGeometry g;
  g.Lpp_m = 18.5;
  g.Lwl_m = 18.5;
  g.B_wl_m = 4.6;
  g.T_m = 1.17;
  g.volume_m3 = 39.9 / 1.025;
  g.wetted_surface_m2 = 78.6;
  g.waterplane_area_m2 = 0.75 * 18.5 * 4.6;
  g.transom_area_m2 = 2.0;
  g.x_ap_b_m = -6.89;
  g.KG_m = 2.0;
  g.x_transom_b_m = -6.89;
  g.stations = {{-6.89, 0.80, 2.2, 2.0}, {2.36, 1.17, 2.3, 3.34}, {11.61, 0.5, 0.0, 0.0}};
  g.rest.hs.B_h = Eigen::Vector3d(6.89, 0, 0.7);
  return g;
}

double ittc(double Re) { return 0.075 / std::pow(std::log10(Re) - 2, 2); }

// ITTC 1957 line, C_F = 0.075/(log10 Re - 2)^2. Published table values (ITTC 1957; e.g.
// Molland et al., Ship Resistance and Propulsion, table of C_F): Re 1e6 -> 4.688e-3,
// 1e7 -> 3.000e-3, 1e8 -> 2.083e-3, 1e9 -> 1.531e-3, 1e10 -> 1.172e-3 (4 digits).
// The brief's 2.954e-3 at 1e7 and 1.536e-3 at 1e9 do not follow from the formula.
TEST(Ittc57Friction, MatchesTabulatedValues) {
  EXPECT_NEAR(ittc57_friction_coefficient(1e6), 4.688e-3, 1e-6);
  EXPECT_NEAR(ittc57_friction_coefficient(1e7), 3.000e-3, 1e-6);
  EXPECT_NEAR(ittc57_friction_coefficient(1e8), 2.083e-3, 1e-6);
  EXPECT_NEAR(ittc57_friction_coefficient(1e9), 1.531e-3, 1e-6);
  EXPECT_NEAR(ittc57_friction_coefficient(1e10), 1.172e-3, 1e-6);
  EXPECT_THROW(ittc57_friction_coefficient(50), std::invalid_argument);
}

// Friction only: R = 1/2 rho u^2 (S - A_T) (1 + k) (C_F + dC_F), exactly (rel. 1e-12),
// and proportional to the wetted area handed in by the Froude-Krylov model.
TEST(ResistanceFriction, ScalesWithInstantaneousWettedArea) {
  const CraftGeometry g = knrm_like();
  const Environment env;
  ResistanceConfig c;
  c.method = "friction_only";
  c.form_factor_k = 0.1;
  c.roughness_allowance = 0.0002;
  const CalmWaterResistance r(g, env, c);
  const double u = 7.0, Re = u * 18.5 / env.nu_m2_s;
  for (double S : {60.0, 78.6, 95.0}) {
    const double expect = 0.5 * env.rho_kg_m3 * u * u * (S - 2.0) * 1.1 * (ittc(Re) + 0.0002);
    EXPECT_NEAR(r.calm_resistance(u, S), expect, 1e-12 * expect) << "S = " << S;
  }
  // Zero area measured (no Froude-Krylov model ran): the rest wetted surface.
  EXPECT_DOUBLE_EQ(r.calm_resistance(u, 0.0), r.calm_resistance(u, 78.6));
}

// Resistance opposes motion: R(-u) = -R(u); R(0) = 0; finite and ~u^2 at tiny speeds.
TEST(ResistanceSign, OddInSurgeVelocityAndSafeNearZero) {
  const CalmWaterResistance r(knrm_like(), Environment{}, ResistanceConfig{});
  for (double u : {0.01, 0.5, 3.0, 6.0, 8.0}) {
    EXPECT_GT(r.calm_resistance(u), 0);
    EXPECT_DOUBLE_EQ(r.calm_resistance(-u), -r.calm_resistance(u));
  }
  EXPECT_EQ(r.calm_resistance(0.0), 0.0);
  EXPECT_TRUE(std::isfinite(r.calm_resistance(1e-9)));
  EXPECT_LT(r.calm_resistance(1e-3), 1e-2);
  // evaluate(): force along -x_b, no moment.
  MotionState s;
  s.velocity_b.x() = 6.0;
  SharedEvaluation sh;
  sh.wetted_area_m2 = 80;
  ForceInput in;
  in.state = &s;
  in.shared = &sh;
  const Wrench w = r.evaluate(in, nullptr);
  EXPECT_DOUBLE_EQ(w.force_b.x(), -r.calm_resistance(6.0, 80));
  EXPECT_EQ(w.force_b.y(), 0);
  EXPECT_EQ(w.moment_b.norm(), 0);
}

// Holtrop & Mennen (1982), "An approximate power prediction method", Int. Shipbuilding
// Progress 29(335), worked example: L 205 m, B 32 m, T 10 m, V 37500 m^3, lcb -0.75 %,
// CM 0.98, CP 0.5833, CWP 0.75, A_BT 20 m^2, h_B 4 m, A_T 16 m^2, 25 kn, rho 1025.
// Published: Fn 0.2868, i_E 12.08 deg, c7 0.1561, c1 1.398, c3 0.0212, c2 0.7595,
// c5 0.9592, m1 -2.1274, c15 -1.69385, m2 -0.1709, lambda 0.6513, R_W 557.11 kN,
// FnT 5.433, R_TR 0. Tolerances: the published rounding of each value; R_W 0.2 %.
TEST(ResistanceHoltrop, ReproducesHoltropMennen1982WorkedExample) {
  HoltropHull h;
  h.L_m = 205;
  h.B_m = 32;
  h.T_m = 10;
  h.volume_m3 = 37500;
  h.CM = 0.98;
  h.CP = 0.5833;
  h.CWP = 0.75;
  h.lcb_percent = -0.75;
  h.A_T_m2 = 16;
  h.A_BT_m2 = 20;
  h.h_B_m = 4;
  h.T_F_m = 10;
  const double u = 25 * 1852.0 / 3600.0;
  const HoltropTerms t = holtrop_terms(h, u, 1025, 9.81, 1982);
  EXPECT_NEAR(t.Fn, 0.2868, 5e-5);
  EXPECT_NEAR(t.i_E_deg, 12.08, 5e-3);
  EXPECT_NEAR(t.c7, 0.1561, 5e-5);
  EXPECT_NEAR(t.c1, 1.398, 5e-4);
  EXPECT_NEAR(t.c3, 0.0212, 5e-5);
  EXPECT_NEAR(t.c2, 0.7595, 5e-5);
  EXPECT_NEAR(t.c5, 0.9592, 5e-5);
  EXPECT_NEAR(t.m1, -2.1274, 5e-5);
  EXPECT_NEAR(t.c15, -1.69385, 5e-6);
  EXPECT_NEAR(t.m_cos, -0.1709, 5e-5);
  EXPECT_NEAR(t.lambda, 0.6513, 5e-5);
  EXPECT_NEAR(t.R_W_N, 557.11e3, 0.002 * 557.11e3);
  EXPECT_NEAR(t.FnT, 5.433, 2e-3);
  EXPECT_EQ(t.R_TR_N, 0.0);
}

// Holtrop (1984) joins the low- (Fn <= 0.4) and high-speed (Fn > 0.55) branches linearly
// in Fn: R_W is continuous at both ends of the blend (rel. 1e-9) and positive.
TEST(ResistanceHoltrop, SpeedBranchesJoinContinuously) {
  const CraftGeometry g = knrm_like();
  const HoltropHull h = holtrop_hull(g);
  const double rho = 1025, grav = 9.81, c = std::sqrt(grav * h.L_m);
  auto rw = [&](double Fn) { return holtrop_terms(h, Fn * c, rho, grav).R_W_N; };
  EXPECT_NEAR(rw(0.4 + 1e-12), rw(0.4), 1e-9 * rw(0.4));
  EXPECT_NEAR(rw(0.55 + 1e-12), rw(0.55), 1e-9 * rw(0.55));
  for (double Fn = 0.1; Fn <= 1.0; Fn += 0.05) EXPECT_GT(rw(Fn), 0) << Fn;
}

// The measured geometry gives Holtrop's form coefficients by their definitions.
TEST(ResistanceHoltrop, HullCoefficientsFromCraftGeometry) {
  const HoltropHull h = holtrop_hull(knrm_like());
  EXPECT_NEAR(h.CM, 3.34 / (4.6 * 1.17), 1e-12);
  EXPECT_NEAR(h.CP, (39.9 / 1.025) / (3.34 * 18.5), 1e-12);
  EXPECT_NEAR(h.CWP, 0.75, 1e-12);
  EXPECT_NEAR(h.lcb_percent, 100 * (0.0 - 0.5 * (-6.89 + 11.61)) / 18.5, 1e-12);
  EXPECT_EQ(h.A_T_m2, 2.0);
}

// Table option: passes through every measured point, is monotone between points of a
// monotone table (Fritsch-Carlson), ~u^2 outside; friction change for another area added.
TEST(ResistanceTable, MonotoneInterpolationThroughMeasuredPoints) {
  ResistanceConfig c;
  c.method = "table";
  c.table_speed_mps = {2, 4, 5, 6, 8};
  c.table_resistance_N = {3000, 20000, 21000, 30000, 42000};
  const CalmWaterResistance r(knrm_like(), Environment{}, c);
  for (std::size_t i = 0; i < c.table_speed_mps.size(); ++i)
    EXPECT_NEAR(r.calm_resistance(c.table_speed_mps[i]), c.table_resistance_N[i], 1e-9);
  double prev = 0;
  for (double u = 0.0; u <= 9.0; u += 0.01) {
    const double R = r.calm_resistance(u);
    EXPECT_GE(R, prev - 1e-9) << u;
    prev = R;
  }
  EXPECT_NEAR(r.calm_resistance(1.0), 3000 * 0.25, 1e-9);
  EXPECT_NEAR(r.calm_resistance(10.0), 42000 * (10.0 / 8) * (10.0 / 8), 1e-6);
  const double dF = r.friction(5.0, 90.0) - r.friction(5.0, 78.6);
  EXPECT_NEAR(r.calm_resistance(5.0, 90.0), 21000 + dF, 1e-9);
}

// The polynomial for the 1-DOF surge model reproduces R(u) over the calm-water speeds
// Fr 0.2-0.6 within 3 % of R at the top speed (degree 4).
TEST(ResistancePolynomial, FitReproducesResistanceCurve) {
  const CalmWaterResistance r(knrm_like(), Environment{}, ResistanceConfig{});
  const double c = std::sqrt(9.81 * 18.5), u0 = 0.2 * c, u1 = 0.6 * c;
  const std::vector<double> p = r.fit_polynomial(u0, u1, 4);
  ASSERT_EQ(p.size(), 5u);
  const double Rmax = r.calm_resistance(u1);
  for (double u = u0; u <= u1; u += 0.1) {
    double R = 0, x = 1;
    for (double pi : p) R += pi * x, x *= u;
    EXPECT_NEAR(R, r.calm_resistance(u), 0.03 * Rmax) << u;
  }
}

// Config: defaults, every bad value reported with its JSON path, unknown keys rejected.
TEST(ResistanceConfig, ParsesAndReportsBadValuesWithPaths) {
  {
    InputIssues issues;
    const nlohmann::json j = nlohmann::json::object();
    JsonReader rd(j, "/resistance", issues);
    const ResistanceConfig c = parse_resistance_config(rd);
    EXPECT_TRUE(issues.empty());
    EXPECT_EQ(c.method, "holtrop");
    EXPECT_EQ(c.form_factor_k, 0.0);
    EXPECT_EQ(c.roughness_allowance, 0.0);
  }
  {
    InputIssues issues;
    const auto j = nlohmann::json::parse(R"({"method": "table", "form_factor_k": -1,
        "table": {"speed_mps": [1, 3, 2], "resistance_N": [1, 2, 3]}, "colour": 1})");
    JsonReader rd(j, "/resistance", issues);
    parse_resistance_config(rd);
    ASSERT_EQ(issues.size(), 3u);
    try {
      issues.throw_if_any();
    } catch (const InputError& e) {
      EXPECT_EQ(e.issues()[0].where, "/resistance/form_factor_k");
      EXPECT_EQ(e.issues()[1].where, "/resistance/table/speed_mps/2");
      EXPECT_EQ(e.issues()[2].where, "/resistance/colour");
    }
  }
  {
    InputIssues issues;
    const auto j = nlohmann::json::parse(R"({"method": "table"})");
    JsonReader rd(j, "/resistance", issues);
    parse_resistance_config(rd);
    EXPECT_EQ(issues.size(), 1u);  // the table is required
  }
}

// The "savitsky" method: Holtrop's resistance (friction on the rest surface plus R_W and
// R_TR) up to volume Froude number 0.5, Savitsky's R where C_V >= 0.6 (with ITTC 1957
// friction on his bottom area), a monotone join between; exact at the table's speeds
// (1e-9) and R rising through the join. In waves the friction change of the wetted
// surface is added, as for a measured table.
TEST(SavitskyResistance, HoltropAtDisplacementSpeedsSavitskyWhenPlaning) {
  CraftGeometry g = knrm_like();  // with the KNRM's hard-chine bottom and G
  g.KG_m = 1.172;
  g.chine_beam_transom_m = 4.761;
  g.deadrise_transom_rad = 23.88 * std::numbers::pi / 180;
  const Environment env;
  ResistanceConfig holtrop, savitsky;
  savitsky.method = "savitsky";
  const double zj = 0.65;
  const CalmWaterResistance h(g, env, holtrop, zj), s(g, env, savitsky, zj);
  const double u_a = 0.5 * std::sqrt(env.g_m_s2 * std::cbrt(g.volume_m3));
  const double u_b = 0.6 * std::sqrt(env.g_m_s2 * 4.761);
  for (double u : {0.25 * u_a, 0.5 * u_a, u_a})
    EXPECT_NEAR(s.calm_resistance(u), h.calm_resistance(u), 1e-9 * h.calm_resistance(u)) << "u " << u;
  for (double u : {u_b, u_b + 1.0, u_b + 2.5}) {
    const auto p = s.planing_attitude(u);
    ASSERT_TRUE(p.has_value()) << "u " << u;
    EXPECT_NEAR(s.calm_resistance(u), p->resistance_N, 1e-9 * p->resistance_N) << "u " << u;
  }
  double prev = 0;
  for (double u = 0.1; u < u_b + 3; u += 0.05) {
    const double R = s.calm_resistance(u);
    EXPECT_GT(R, prev) << "u " << u;
    prev = R;
  }
  EXPECT_NEAR(s.calm_resistance(-u_b), -s.calm_resistance(u_b), 1e-12 * s.calm_resistance(u_b));
  const double u = u_b + 1;
  EXPECT_NEAR(s.calm_resistance(u, 90.0) - s.calm_resistance(u, 78.6), s.friction(u, 90.0) - s.friction(u, 78.6),
              1e-9 * s.calm_resistance(u));
  // KNRM at Fr 0.46 (6.2 m/s): R / Delta 0.08 for a planing bottom at 4.2 deg trim,
  // against Holtrop's 0.036 (docs/forces/resistance.md).
  const auto p46 = s.planing_attitude(6.2);
  ASSERT_TRUE(p46.has_value());
  const double W = env.rho_kg_m3 * env.g_m_s2 * g.volume_m3;
  EXPECT_GT(p46->resistance_N / W, 0.07);
  EXPECT_LT(p46->resistance_N / W, 0.10);
  EXPECT_GT(p46->trim_rad / (std::numbers::pi / 180), 3.0);
  EXPECT_LT(p46->trim_rad / (std::numbers::pi / 180), 6.0);
}


}  // namespace
}  // namespace broach

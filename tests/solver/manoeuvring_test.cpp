// Linear manoeuvring derivatives of Clarke, Gedling & Hine (1983) and the hull's
// manoeuvring force model (solver/forces/manoeuvring.hpp).
#include "solver/forces/manoeuvring.hpp"

#include <gtest/gtest.h>

#include "evaluate_model.hpp"

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "solver/core/input_error.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double pi = std::numbers::pi;

// The KNRM Concept 2 at rest, rough figures (Table 1 and the case): Lpp 18.5, B_wl 5.0,
// T 1.17, CB 0.37, LCG 6.89 m from AP, KG 2.0 m (G 0.83 m above the waterline).
CraftGeometry knrm() {
  CraftGeometry g;
  g.Lpp_m = 18.5;
  g.Lwl_m = 18.5;
  g.B_wl_m = 5.0;
  g.T_m = 1.17;
  g.block_coefficient = 0.37;
  g.volume_m3 = 39.9 / 1.025;
  g.KG_m = 2.0;
  g.zG_above_water_m = 2.0 - 1.17;
  g.x_ap_b_m = -6.89;
  return g;
}

Wrench evaluate(const ForceModel& m, const MotionState& s) { return testing::evaluate_model(m, s); }

MotionState moving(double u, double v, double r, double p = 0) {
  MotionState s;
  s.velocity_b = {u, v, 0};
  s.omega_b = {p, 0, r};
  return s;
}

// Slender-body limit. Clarke et al. built each regression as the slender-body value of a
// flat plate of draft T (the hull with its mirror image in the free surface: a plate of
// span 2T) times a correction in B/T, B/L, CB. For B -> 0 the corrections vanish and
//   Y'_v    -> -pi (T/L)^2   Jones' low-aspect-ratio lift: C_L = (pi/2) A alpha on the
//                            double plate (A = 2T/L, area 2TL), halved for the real hull
//   Y'_vdot -> -pi (T/L)^2   strip added mass rho pi T^2 / 2 per metre (half the plate
//                            of half-span T in unbounded fluid), over L, per 1/2 rho L^3
//   N'_rdot -> -pi (T/L)^2 / 12   the same strips weighted by x^2 (int x^2 = L^3/12)
//   Y'_rdot, N'_vdot -> 0    fore-aft symmetric plate
// Tolerance 1e-9 relative (B = 1e-9 m leaves terms of order B/T ~ 1e-9).
TEST(ManoeuvringClarke, ReducesToSlenderFlatPlateAsBeamVanishes) {
  const double L = 18.5, T = 1.17, S = pi * (T / L) * (T / L);
  const ClarkeDerivatives c = clarke_1983(L, 1e-9, T, 0.5);
  EXPECT_NEAR(c.Yv / -S, 1.0, 1e-9);
  EXPECT_NEAR(c.Yvdot / -S, 1.0, 1e-9);
  EXPECT_NEAR(c.Nrdot / (-S / 12), 1.0, 1e-9);
  EXPECT_NEAR(c.Yrdot / S, 0.0, 1e-9);
  EXPECT_NEAR(c.Nvdot / S, 0.0, 1e-9);
}

// Clarke's regressions evaluated by hand for the KNRM craft (L 18.5, B 5.0, T 1.17,
// CB 0.37: S = pi (T/L)^2 = 0.0125651, B/T = 4.27350, B/L = 0.270270, T/L = 0.0632432):
//   Y'_v = -S (1 + 0.40*0.37*4.2735)              = -0.0205127
//   Y'_r = -S (-0.5 + 2.2*0.27027 - 0.08*4.2735)  = +0.0031073
//   N'_v = -S (0.5 + 2.4*0.0632432)               = -0.0081898
//   N'_r = -S (0.25 + 0.039*4.2735 - 0.56*0.27027) = -0.0033338
// No worked example of Clarke's own paper was at hand, so this checks the transcription
// of the published formulas against an independent hand evaluation (tolerance 1e-4
// relative, the rounding of the hand figures).
TEST(ManoeuvringClarke, KnrmDerivativesMatchHandEvaluationOfTheRegressions) {
  const ClarkeDerivatives c = clarke_1983(18.5, 5.0, 1.17, 0.37);
  EXPECT_NEAR(c.Yv / -0.0205127, 1.0, 1e-4);
  EXPECT_NEAR(c.Yr / 0.0031073, 1.0, 1e-4);
  EXPECT_NEAR(c.Nv / -0.0081898, 1.0, 1e-4);
  EXPECT_NEAR(c.Nr / -0.0033338, 1.0, 1e-4);
}

// Signs in the body frame (x fwd, y stbd, z down; docs/solver.md): sway damping Y_v < 0,
// yaw damping N_r < 0, the destabilising Munk-like N_v < 0 (all about G), and a craft
// drifting to starboard (v > 0) feels a force to port (Y < 0) acting below G, which
// rolls it starboard side down (K > 0).
TEST(ManoeuvringSigns, DampingDerivativesNegativeAndDriftToStarboardPushesToPort) {
  Manoeuvring m({}, knrm(), Environment{});
  const HullDerivatives& d = m.derivatives();
  EXPECT_LT(d.Yv, 0);
  EXPECT_LT(d.Nr, 0);
  EXPECT_LT(d.Nv, 0);
  EXPECT_GT(d.Kv, 0);
  const Wrench w = evaluate(m, moving(10, 0.5, 0));
  EXPECT_LT(w.force_b.y(), 0);
  EXPECT_GT(w.moment_b.x(), 0);
  EXPECT_LT(w.moment_b.z(), 0);  // N_v < 0
  // Turning to starboard (r > 0) is resisted: N < 0.
  EXPECT_LT(evaluate(m, moving(10, 0, 0.1)).moment_b.z(), 0);
}

// The force is Clarke's own (L^2, L^3 primes about midship) moved to G: at a point of
// the hull at midship the sway velocity is v + x_m r, and N_G = N_mid + x_m Y, with
// x_m = -6.89 + 9.25 = 2.36 m. Independent dimensional evaluation, tolerance 1e-12.
TEST(ManoeuvringPrimes, ForceEqualsClarkeDimensionalForceMovedFromMidshipToG) {
  const CraftGeometry g = knrm();
  const Environment env;
  Manoeuvring m({}, g, env);
  const double u = 9.0, v = -0.7, r = 0.08, U = std::hypot(u, v), L = 18.5, rho = env.rho_kg_m3;
  const double xm = 2.36;
  const ClarkeDerivatives c = clarke_1983(18.5, 5.0, 1.17, 0.37);
  const double vm = v + xm * r;
  const double Y = 0.5 * rho * L * L * U * U * (c.Yv * vm / U + c.Yr * r * L / U);
  const double Nmid = 0.5 * rho * L * L * L * U * U * (c.Nv * vm / U + c.Nr * r * L / U);
  const double N = Nmid + xm * Y;
  const Wrench w = evaluate(m, moving(u, v, r));
  EXPECT_NEAR(w.force_b.y() / Y, 1.0, 1e-12);
  EXPECT_NEAR(w.moment_b.z() / N, 1.0, 1e-12);
  // K from the centre of lateral pressure 0.83 + 0.5*1.17 = 1.415 m below G.
  EXPECT_NEAR(m.z_cp_b_m(), 1.415, 1e-12);
  EXPECT_NEAR(w.moment_b.x() / (-1.415 * Y), 1.0, 1e-12);
}

// The paper's primes are Clarke's times L/B: Y'_v = -0.0205127 * 3.7 = -0.0758970
// (G and midship coincide when x_ap = -L/2, so no transfer). Tolerance 1e-4.
TEST(ManoeuvringPrimes, PaperPrimesAreClarkePrimesTimesLengthOverBeam) {
  CraftGeometry g = knrm();
  g.x_ap_b_m = -g.Lpp_m / 2;
  Manoeuvring m({}, g, Environment{});
  EXPECT_NEAR(m.derivatives().Yv / -0.0758970, 1.0, 1e-4);
  EXPECT_NEAR(m.derivatives().Nr / (-0.0033338 * 3.7), 1.0, 1e-4);
  EXPECT_NEAR(m.derivatives().Yvdot / (m.clarke().Yvdot * 3.7), 1.0, 1e-12);
}

// Straight steady running (v = r = p = 0): no manoeuvring force. At rest and creeping
// (U -> 0) the force stays finite and goes to zero like U |v|.
TEST(ManoeuvringStraightRunning, ForceVanishesWithoutDriftOrYawAndAtRest) {
  Manoeuvring m({}, knrm(), Environment{});
  const Wrench w = evaluate(m, moving(12, 0, 0));
  EXPECT_EQ(w.vector().norm(), 0.0);
  const Wrench rest = evaluate(m, moving(0, 0, 0));
  EXPECT_EQ(rest.vector().norm(), 0.0);
  const Wrench creep = evaluate(m, moving(0, 1e-4, 1e-5));
  EXPECT_TRUE(creep.vector().allFinite());
  EXPECT_LT(creep.vector().norm(), 1e-2);
}

// Added mass from the regression: reported always, applied only on request. Sway added
// mass positive (-Y_vdot > 0): 1/2 rho B L^2 (-Y'_vdot).
TEST(ManoeuvringAddedMass, RegressionAddedMassOnlyOnRequestAndPositiveInSway) {
  const Environment env;
  Manoeuvring off({}, knrm(), env);
  EXPECT_EQ(off.added_mass_b().norm(), 0.0);
  const double a22 = off.regression_added_mass_b()(1, 1);
  EXPECT_GT(a22, 0);
  EXPECT_NEAR(a22 / (-0.5 * env.rho_kg_m3 * 5.0 * 18.5 * 18.5 * off.derivatives().Yvdot), 1.0,
              1e-12);
  EXPECT_GT(off.regression_added_mass_b()(5, 5), 0);
  ManoeuvringConfig on;
  on.apply_added_mass = true;
  EXPECT_EQ(Manoeuvring(on, knrm(), env).added_mass_b(), off.regression_added_mass_b());
}

// Config: defaults, values, and unknown keys rejected with their JSON path.
TEST(ManoeuvringConfigParse, ReadsKeysAndRejectsUnknownWithPath) {
  InputIssues issues;
  const auto j = nlohmann::json::parse(
      R"({"apply_added_mass": true, "lateral_centre_depth_over_T": 0.6, "spede": 1})");
  JsonReader r(j, "/manoeuvring/hull", issues);
  const ManoeuvringConfig c = parse_manoeuvring_config(r);
  EXPECT_TRUE(c.apply_added_mass);
  EXPECT_DOUBLE_EQ(c.lateral_centre_depth_over_T, 0.6);
  ASSERT_EQ(issues.size(), 1u);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "/manoeuvring/hull/spede");
  }
}

}  // namespace
}  // namespace broach

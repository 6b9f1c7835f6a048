// Skeg lift as low-aspect-ratio lifting surfaces (solver/forces/skeg_lift.hpp).
#include "solver/forces/skeg_lift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "solver/core/input_error.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double pi = std::numbers::pi;

// Whicker & Fehlner (1958) lift-curve slope C_La = 1.8 pi A / (cos L sqrt(A^2/cos^4 L + 4) + 1.8),
// evaluated by hand for an unswept surface:
//   A = 1: 1.8 pi / (sqrt 5 + 1.8) = 5.6548668 / 4.0360680 = 1.4010831 per rad (0.02445 per deg)
//   A = 2: 3.6 pi / (sqrt 8 + 1.8) = 11.3097336 / 4.6284271 = 2.4435371 per rad (0.04265 per deg)
// Helmbold A = 1: 2 pi / (sqrt 5 + 2) = 6.2831853 / 4.2360680 = 1.4832588. Tolerance 1e-6
// relative (hand rounding to 8 digits).
TEST(SkegLiftSlope, WhickerFehlnerAndHelmboldValuesForAspectRatiosOneAndTwo) {
  EXPECT_NEAR(lift_slope_whicker_fehlner(1.0) / 1.4010831, 1.0, 1e-6);
  EXPECT_NEAR(lift_slope_whicker_fehlner(2.0) / 2.4435371, 1.0, 1e-6);
  EXPECT_NEAR(lift_slope_helmbold(1.0) / 1.4832588, 1.0, 1e-6);
  // Sweep lowers the slope at moderate aspect ratio (cos L factor in the denominator
  // wins over A^2/cos^4 L only for small A): A = 2, 20 deg sweep, hand value
  //   cos 20 = 0.9396926; A^2/cos^4 = 4/0.7797282 = 5.1299924; sqrt(9.1299924) = 3.0215877
  //   denominator 0.9396926*3.0215877 + 1.8 = 4.6393637;  slope = 11.3097336/4.6393637 = 2.4377769
  EXPECT_NEAR(lift_slope_whicker_fehlner(2.0, 20 * pi / 180) / 2.4377769, 1.0, 1e-6);
}

// Limits: Helmbold's formula tends to Jones' slender-wing pi A/2 as A -> 0 and to the
// two-dimensional 2 pi as A -> infinity; Whicker-Fehlner to 0.9 * 2 pi (their section
// efficiency) as A -> infinity and to 1.8 pi A / 3.8 = 0.947 (pi A/2) as A -> 0.
TEST(SkegLiftSlope, SlenderWingAndTwoDimensionalLimits) {
  EXPECT_NEAR(lift_slope_helmbold(1e-4) / lift_slope_jones(1e-4), 1.0, 1e-8);
  EXPECT_NEAR(lift_slope_helmbold(1e6) / (2 * pi), 1.0, 1e-5);
  EXPECT_NEAR(lift_slope_whicker_fehlner(1e6) / (1.8 * pi), 1.0, 1e-5);
  EXPECT_NEAR(lift_slope_whicker_fehlner(1e-4) / lift_slope_jones(1e-4), 1.8 / 1.9, 1e-6);
}

// The case's skegs (appendages.hpp defaults): span 0.45 m, chords 3.60/2.40 (mean 3.0),
// area 1.35 m2, 1.2 m off the centre plane, quarter chord about 5.5 m aft of G and mid
// span 1.7 m below it (rough figures for the test).
CraftGeometry with_skegs() {
  CraftGeometry g;
  g.Lpp_m = 18.5;
  g.B_wl_m = 5.0;
  g.T_m = 1.17;
  for (double y : {-1.2, 1.2}) g.skegs.push_back({-5.5, y, 1.7, 0.45, 3.0, 1.35});
  return g;
}

Wrench evaluate(const ForceModel& m, double u, double v, double r, double p = 0) {
  MotionState s;
  s.velocity_b = {u, v, 0};
  s.omega_b = {p, 0, r};
  Controls c;
  SharedEvaluation shared;
  ForceInput in;
  in.state = &s;
  in.controls = &c;
  in.shared = &shared;
  return m.evaluate(in, nullptr);
}

// Effective aspect ratio doubled by the hull (reflection plane): A_e = 2 * 0.45^2/1.35 = 0.3.
// Small drift: Y = -1/2 rho U^2 A_s C_La alpha with alpha = atan(v/u), both skegs; the
// force to port acts aft of G, so it turns the bow into the drift (N > 0 for v > 0, the
// skegs' directional stability) and, below G, rolls to starboard (K > 0).
// Tolerance 1e-12 relative.
TEST(SkegLiftForce, SmallDriftGivesLinearLiftAtBothSkegs) {
  const Environment env;
  SkegLift m({}, with_skegs(), env);
  ASSERT_EQ(m.fins().size(), 2u);
  EXPECT_NEAR(m.fins()[0].aspect_ratio, 0.3, 1e-12);
  const double a = lift_slope_whicker_fehlner(0.3);
  const double u = 10, v = 0.2, alpha = std::atan2(v, u);
  const double Y = -2 * 0.5 * env.rho_kg_m3 * (u * u + v * v) * 1.35 * a * alpha;
  const Wrench w = evaluate(m, u, v, 0);
  EXPECT_NEAR(w.force_b.y() / Y, 1.0, 1e-12);
  EXPECT_LT(w.force_b.y(), 0);
  EXPECT_NEAR(w.moment_b.z() / (-5.5 * Y), 1.0, 1e-12);
  EXPECT_GT(w.moment_b.z(), 0);
  EXPECT_NEAR(w.moment_b.x() / (-1.7 * Y), 1.0, 1e-12);
}

// Roll rate: a skeg below G moves to port when p > 0 (v_s = -p z), so its lift pushes it
// to starboard and the roll moment opposes p (K p < 0): the skegs damp roll. Yaw rate:
// the skegs aft of G move to port when r > 0 (v_s = r x < 0) and resist the turn (N r < 0).
TEST(SkegLiftForce, RollAndYawRatesAreDamped) {
  SkegLift m({}, with_skegs(), Environment{});
  const Wrench roll = evaluate(m, 10, 0, 0, 0.2);
  EXPECT_LT(roll.moment_b.x() * 0.2, 0);
  const Wrench yaw = evaluate(m, 10, 0, 0.1);
  EXPECT_LT(yaw.moment_b.z() * 0.1, 0);
}

// Stall: past the stall angle the lift coefficient is held at C_La alpha_stall.
TEST(SkegLiftForce, LiftCoefficientHeldBeyondStall) {
  SkegLiftConfig cfg;
  cfg.stall_angle_deg = 20;
  const Environment env;
  SkegLift m(cfg, with_skegs(), env);
  const double u = 2, v = 2;  // 45 deg
  const double a = lift_slope_whicker_fehlner(0.3);
  const double Y = -2 * 0.5 * env.rho_kg_m3 * (u * u + v * v) * 1.35 * a * (20 * pi / 180);
  EXPECT_NEAR(evaluate(m, u, v, 0).force_b.y() / Y, 1.0, 1e-12);
}

// Straight steady running, rest, and a craft without skegs: no force.
TEST(SkegLiftStraightRunning, NoForceWithoutCrossFlowOrSkegs) {
  SkegLift m({}, with_skegs(), Environment{});
  EXPECT_EQ(evaluate(m, 12, 0, 0).vector().norm(), 0.0);
  EXPECT_EQ(evaluate(m, 0, 0, 0).vector().norm(), 0.0);
  EXPECT_TRUE(evaluate(m, 0, 1e-6, 0).vector().allFinite());
  CraftGeometry bare = with_skegs();
  bare.skegs.clear();
  EXPECT_EQ(evaluate(SkegLift({}, bare, Environment{}), 10, 1, 0.1, 0.1).vector().norm(), 0.0);
}

TEST(SkegLiftConfigParse, ChoosesFormulaAndRejectsUnknownWithPath) {
  InputIssues issues;
  const auto j = nlohmann::json::parse(R"({"lift_slope": "helmbold", "stall_deg": 30})");
  JsonReader r(j, "/manoeuvring/skeg_lift", issues);
  const SkegLiftConfig c = parse_skeg_lift_config(r);
  EXPECT_EQ(c.formula, LiftSlopeFormula::helmbold);
  ASSERT_EQ(issues.size(), 1u);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "/manoeuvring/skeg_lift/stall_deg");
  }
}

}  // namespace
}  // namespace broach

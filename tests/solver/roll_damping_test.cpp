// Empirical viscous roll damping (solver/forces/roll_damping.hpp).
#include "solver/forces/roll_damping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "solver/core/input_error.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {
constexpr double pi = std::numbers::pi;

// KNRM at rest, rough figures: Lpp 18.5, B 5.0, T 1.17, V 38.93 m3, GM 1.46 m, G 0.83 m
// above the waterline, a V-bottom midship station (C_M = 0.65).
CraftGeometry knrm() {
  CraftGeometry g;
  g.Lpp_m = 18.5;
  g.B_wl_m = 5.0;
  g.T_m = 1.17;
  g.volume_m3 = 39.9 / 1.025;
  g.zG_above_water_m = 0.83;
  g.x_ap_b_m = -6.89;
  g.rest.GM_T_m = 1.46;
  g.stations.push_back({2.36, 1.17, 2.5, 0.65 * 5.0 * 1.17});
  return g;
}
constexpr double I44 = 39900 * 2.22 * 2.22 * 1.2;  // m kxx^2 plus 20 % added inertia (assumed)

double roll_moment(const RollDamping& m, double u, double p) {
  MotionState s;
  s.velocity_b = {u, 0, 0};
  s.omega_b = {p, 0, 0};
  ForceInput in;
  in.state = &s;
  return m.evaluate(in, nullptr).moment_b.x();
}

// Damping dissipates: K p <= 0 for every roll rate and speed.
TEST(RollDampingEnergy, MomentAlwaysOpposesRollRate) {
  RollDamping m({}, knrm(), Environment{}, I44);
  for (double u : {0.0, 3.0, 8.0, 15.0})
    for (double p : {-1.0, -0.1, -0.01, 0.0, 0.02, 0.3, 1.2})
      EXPECT_LE(roll_moment(m, u, p) * p, 0.0);
  EXPECT_EQ(roll_moment(m, 10, 0), 0.0);
}

// Ikeda's lift damping is proportional to speed: the moment's speed-dependent part
// doubles when U doubles (tolerance 1e-12 relative).
TEST(RollDampingLift, LiftPartGrowsLinearlyWithSpeed) {
  RollDamping m({}, knrm(), Environment{}, I44);
  const double p = 0.1;
  const double k0 = roll_moment(m, 0, p), k1 = roll_moment(m, 5, p), k2 = roll_moment(m, 10, p);
  EXPECT_LT(k2, k1);
  EXPECT_NEAR((k2 - k0) / (2 * (k1 - k0)), 1.0, 1e-12);
  EXPECT_NEAR((k1 - k0) / (-m.coefficients().BL_per_speed * 5 * p), 1.0, 1e-12);
}

// Ikeda, Himeno & Tanaka (1978) lift damping for the KNRM by hand, kappa = 0 (C_M 0.65):
//   k_N = 2 pi 1.17/18.5 = 0.397371; l_O = 0.351, l_R = 0.585; OG = -0.83
//   bracket = 1 + 1.4*0.83/0.585 + 0.7*0.83^2/(0.351*0.585) = 1 + 1.986325 + 2.348504 = 5.334828
//   B_L/U = 0.5*1025*18.5*1.17*0.397369*0.351*0.585*5.334828 = 4828.7 N m s/rad per m/s
// Tolerance 1e-4 relative (hand rounding).
TEST(RollDampingLift, IkedaLiftCoefficientForTheKnrmByHand) {
  RollDamping m({}, knrm(), Environment{}, I44);
  EXPECT_NEAR(m.coefficients().midship_coefficient, 0.65, 1e-12);
  EXPECT_EQ(m.coefficients().kappa, 0.0);
  EXPECT_NEAR(m.coefficients().BL_per_speed / 4828.7, 1.0, 1e-4);
}

// The fractions mean what they say. Linear: B1 = 2 zeta_1 sqrt(C44 I44). Quadratic: over
// one cycle of harmonic roll phi = phi_a sin(w t) at phi_a = phi_ref, B2 |p| p dissipates
// the same energy as a linear damper of zeta_2 of critical, pi (2 zeta_2 I44 w) w phi_a^2,
// at any frequency w. Numerical cycle integral (20000 steps), tolerance 1e-6 relative.
TEST(RollDampingFractions, QuadraticPartDissipatesLikeItsEquivalentFraction) {
  RollDampingConfig cfg;
  cfg.linear_fraction = 0.04;
  cfg.quadratic_fraction = 0.05;
  const Environment env;
  RollDamping m(cfg, knrm(), env, I44);
  const double C44 = env.rho_kg_m3 * env.g_m_s2 * (39.9 / 1.025) * 1.46;
  EXPECT_NEAR(m.coefficients().B1 / (2 * 0.04 * std::sqrt(C44 * I44)), 1.0, 1e-12);
  RollDampingConfig quad = cfg;
  quad.linear_fraction = 0;
  quad.lift_factor = 0;
  RollDamping mq(quad, knrm(), env, I44);
  const double phi_a = 10 * pi / 180;
  for (double w : {0.8, 2.5}) {
    const int n = 20000;
    double E = 0;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) * (2 * pi / w) / n, dt = (2 * pi / w) / n;
      const double p = phi_a * w * std::cos(w * t);
      E += -roll_moment(mq, 0, p) * p * dt;
    }
    const double E_lin = pi * (2 * 0.05 * I44 * w) * w * phi_a * phi_a;
    EXPECT_NEAR(E / E_lin, 1.0, 1e-6) << w;
  }
}

// Straight steady running (p = 0): no roll moment.
TEST(RollDampingStraightRunning, NoMomentWithoutRollRate) {
  RollDamping m({}, knrm(), Environment{}, I44);
  EXPECT_EQ(roll_moment(m, 12, 0), 0.0);
}

TEST(RollDampingConfigParse, OverridesAndUnknownKeysWithPath) {
  InputIssues issues;
  const auto j = nlohmann::json::parse(R"({"B1_Nms_rad": 1000, "linear": 0.1})");
  JsonReader r(j, "/manoeuvring/roll_damping", issues);
  const RollDampingConfig c = parse_roll_damping_config(r);
  EXPECT_EQ(c.B1_Nms_rad, 1000);
  ASSERT_EQ(issues.size(), 1u);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "/manoeuvring/roll_damping/linear");
  }
  RollDamping m(c, knrm(), Environment{}, I44);
  EXPECT_EQ(m.coefficients().B1, 1000);
}

}  // namespace
}  // namespace broach

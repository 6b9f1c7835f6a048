// Water-jet momentum model: thrust, steering signs, momentum conservation under
// deflection, the thrust polynomial T(u, n) of the 1-DOF surge model and its inverse.
#include "solver/forces/waterjet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

namespace broach {
namespace {
constexpr double deg = std::numbers::pi / 180;

CraftGeometry origin() {
  CraftGeometry g;  // G 6.89 m forward of the AP and 2.0 m above the baseline (Table 1)
  g.x_ap_b_m = -6.89;
  g.KG_m = 2.0;
  return g;
}

Wrench eval(const Waterjet& j, double u, double n, double delta, double r = 0) {
  MotionState s;
  s.velocity_b.x() = u;
  s.omega_b.z() = r;
  Controls c{n, delta};
  ForceInput in;
  in.state = &s;
  in.controls = &c;
  return j.evaluate(in, nullptr);
}

// Momentum balance at delta = 0: T = 2 (1 - t) rho Q (u_j - (1 - w) u), Q = A_n k_j n,
// exactly (rel. 1e-12); T falls linearly with the inflow speed.
TEST(WaterJetThrust, MomentumBalanceFallsWithInflow) {
  WaterjetConfig c;
  c.thrust_deduction = 0.03;
  const Environment env;
  const Waterjet j(origin(), env, c);
  const double n = 20;
  const double uj = c.jet_velocity_per_rev_m * n, Q = c.nozzle_area_m2 * uj;
  double prev = 1e300;
  for (double u : {0.0, 3.0, 6.0, 9.0, 12.0}) {
    const double T = 2 * 0.97 * env.rho_kg_m3 * Q * (uj - 0.95 * u);
    const Wrench w = eval(j, u, n, 0);
    EXPECT_NEAR(w.force_b.x(), T, 1e-12 * T) << u;
    EXPECT_NEAR(w.force_b.y(), 0, 1e-9);
    EXPECT_NEAR(w.moment_b.z(), 0, 1e-9);  // symmetric jets: no yaw moment
    EXPECT_LT(w.force_b.x(), prev);
    prev = w.force_b.x();
  }
  EXPECT_EQ(eval(j, 5, -3, 0).force_b.norm(), 0.0);  // n < 0: pump stopped, no force
}

// docs/solver.md: positive delta turns the bow to port, a negative yaw moment; the jets
// are aft of G so the side force is to starboard (+y_b). N = sum x_n Y exactly.
TEST(WaterJetSteering, PositiveDeltaGivesStarboardForceAndNegativeYawMoment) {
  for (const char* model : {"jet_momentum", "net_thrust"}) {
    WaterjetConfig c;
    c.side_force_model = model;
    const Waterjet j(origin(), Environment{}, c);
    const Wrench w = eval(j, 6.0, 20, 10 * deg);
    EXPECT_GT(w.force_b.y(), 0) << model;
    EXPECT_LT(w.moment_b.z(), 0) << model;
    EXPECT_NEAR(w.moment_b.z(), j.nozzle_b(0).x() * w.force_b.y(), 1e-9 * std::abs(w.moment_b.z()));
    EXPECT_LT(j.nozzle_b(0).x(), 0);  // nozzles aft of G
    EXPECT_GT(j.nozzle_b(0).z(), 0);  // below G
    // Side force below G: heel moment -z Y (starboard force below G heels to port).
    EXPECT_NEAR(w.moment_b.x(), -j.nozzle_b(0).z() * w.force_b.y(),
                1e-9 * std::abs(w.moment_b.x()));
    const Wrench m = eval(j, 6.0, 20, -10 * deg);
    EXPECT_NEAR(m.force_b.y(), -w.force_b.y(), 1e-9);
    EXPECT_NEAR(m.moment_b.z(), -w.moment_b.z(), 1e-6);
  }
}

// Conservation of momentum under deflection: with no inflow term (u = 0, t = 0) the jet
// force has magnitude rho Q u_j per jet at any delta (rel. 1e-12).
TEST(WaterJetSteering, DeflectionConservesJetMomentum) {
  WaterjetConfig c;
  c.count = 1;
  const Environment env;
  const Waterjet j(origin(), env, c);
  const double n = 25, uj = c.jet_velocity_per_rev_m * n, Q = c.nozzle_area_m2 * uj;
  for (double d : {0.0, 5.0, 15.0, 23.0, -23.0}) {
    const Wrench w = eval(j, 0.0, n, d * deg);
    EXPECT_NEAR(w.force_b.head<2>().norm(), env.rho_kg_m3 * Q * uj, 1e-12 * env.rho_kg_m3 * Q * uj);
    EXPECT_NEAR(w.force_b.y(), env.rho_kg_m3 * Q * uj * std::sin(d * deg), 1e-9);
  }
}

// The polynomial T = tau0 n^2 + tau1 u n + tau2 u^2 reproduces evaluate() at delta = 0
// (rel. 1e-12), and jet_setting_for_thrust inverts it (rel. 1e-10).
TEST(WaterJetThrust, ThrustCoefficientsReproduceEvaluateAndInvert) {
  WaterjetConfig c;
  c.wake_fraction = 0.08;
  c.thrust_deduction = 0.02;
  const Waterjet j(origin(), Environment{}, c);
  const ThrustCoefficients k = j.thrust_coefficients();
  EXPECT_GT(k.tau0, 0);
  EXPECT_LT(k.tau1, 0);
  EXPECT_EQ(k.tau2, 0);
  for (double u : {0.0, 2.7, 5.4, 8.1, 18.0})
    for (double n : {5.0, 15.0, 30.0}) {
      const double T = k.tau0 * n * n + k.tau1 * u * n + k.tau2 * u * u;
      EXPECT_NEAR(eval(j, u, n, 0).force_b.x(), T, 1e-12 * std::abs(T) + 1e-9);
      if (T >= 0) {
        EXPECT_NEAR(j.jet_setting_for_thrust(T, u), n, 1e-10 * n);
      }
    }
  EXPECT_THROW(j.jet_setting_for_thrust(-1, 5), std::invalid_argument);
}

// Maximum steering moment at |delta| = 23 deg: |N| = 2 rho Q u_j sin(23 deg) |x_n| for the
// jet-momentum model (independent of u), and falls with u for the net-thrust model.
TEST(WaterJetSteering, MaximumSteeringMoment) {
  WaterjetConfig c;
  const Environment env;
  const Waterjet j(origin(), env, c);
  const double n = 20, uj = c.jet_velocity_per_rev_m * n, Q = c.nozzle_area_m2 * uj;
  const double N = 2 * env.rho_kg_m3 * Q * uj * std::sin(23 * deg) * std::abs(j.nozzle_b(0).x());
  EXPECT_NEAR(j.max_steering_moment(6.0, n), N, 1e-9 * N);
  EXPECT_NEAR(j.max_steering_moment(9.0, n), N, 1e-9 * N);
  c.side_force_model = "net_thrust";
  const Waterjet jn(origin(), env, c);
  EXPECT_LT(jn.max_steering_moment(9.0, n), jn.max_steering_moment(6.0, n));
}

// Yaw rate: the starboard inlet (y > 0) meets a slower inflow u - r y when r > 0, so
// the starboard jet pushes harder and the jets damp the yaw (N < 0 for r > 0).
TEST(WaterJetThrust, YawRateGivesDifferentialThrust) {
  const Waterjet j(origin(), Environment{}, WaterjetConfig{});
  EXPECT_LT(eval(j, 6.0, 20, 0, 0.1).moment_b.z(), 0);
}

TEST(WaterJetConfig, ParsesAndReportsBadValuesWithPaths) {
  InputIssues issues;
  const auto j = nlohmann::json::parse(R"({"nozzle_area_m2": 0, "wake_fraction": 0.9,
      "side_force_model": "magic", "nozzle_x_from_AP_m": 3.0, "pump": 1})");
  JsonReader rd(j, "/waterjet", issues);
  parse_waterjet_config(rd);
  ASSERT_EQ(issues.size(), 5u);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "/waterjet/nozzle_area_m2");
    EXPECT_EQ(e.issues()[1].where, "/waterjet/wake_fraction");
    EXPECT_EQ(e.issues()[2].where, "/waterjet/side_force_model");
    EXPECT_EQ(e.issues()[3].where, "/waterjet/nozzle_x_from_AP_m");
    EXPECT_EQ(e.issues()[4].where, "/waterjet/pump");
  }
  InputIssues ok;
  const nlohmann::json empty = nlohmann::json::object();
  JsonReader r2(empty, "/waterjet", ok);
  const WaterjetConfig d = parse_waterjet_config(r2);
  EXPECT_TRUE(ok.empty());
  EXPECT_EQ(d.count, 2);
}

}  // namespace
}  // namespace broach

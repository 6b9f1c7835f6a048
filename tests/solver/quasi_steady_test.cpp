// Quasi-steady analysis of section 5.2 (solver/quasi_steady.hpp) on the KNRM craft: the
// symmetry of following seas, the longitudinal wave force against the surge model's
// Froude-Krylov fit, and the paper's case (Fr 0.46, H/lambda 0.06, lambda/L 1.60) with the
// trends the paper states between 20 and 40 degrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "knrm_craft.hpp"
#include "solver/quasi_steady.hpp"
#include "solver/surge/craft_surge.hpp"

namespace broach {
namespace {
constexpr double kDeg = std::numbers::pi / 180;

TEST(QuasiSteady, FollowingSeasHaveNoYawMomentAndNoHeel) {
  // chi = 0: the craft and the wave are symmetric about the centre plane, so the settled
  // roll, the wave yaw moment and the wave force's sideways part vanish at every xi.
  QuasiSteadyRequest r;
  r.headings_rad = {0.0};
  r.points = 8;
  const QuasiSteadyResult q = quasi_steady(testing::knrm_craft(), r);
  const auto& b = testing::knrm_craft();
  const double WL = b.craft.body.mass_kg * b.craft.g_m_s2 * b.craft.Lpp_m;
  for (const auto& p : q.headings[0].points) {
    EXPECT_TRUE(p.converged) << p.xi_over_lambda;
    EXPECT_LT(std::abs(p.roll_rad), 1e-4) << p.xi_over_lambda;  // mesh and Newton-tolerance level
    EXPECT_LT(std::abs(p.N_wave_Nm), 1e-5 * WL) << p.xi_over_lambda;
  }
}

TEST(QuasiSteady, LongitudinalWaveForceMatchesTheSurgeModelsAmplitude) {
  // At chi = 0 the settled X_wave swings about as far as the surge model's f (which is
  // measured at the frozen calm attitude, linear in H): within 35 %, the difference being
  // the heave and pitch the craft takes in the wave and the nonlinearity at H/lambda 0.06.
  QuasiSteadyRequest r;
  r.headings_rad = {0.0};
  r.points = 24;
  const auto& b = testing::knrm_craft();
  const QuasiSteadyResult q = quasi_steady(b, r);
  double xmax = -1e300, xmin = 1e300;
  for (const auto& p : q.headings[0].points) xmax = std::max(xmax, p.X_wave_N), xmin = std::min(xmin, p.X_wave_N);
  const surge::CraftSurge cs = surge::craft_surge(b);
  const surge::SurgeWaveForce w = surge::surge_wave_force(b, cs, q.wave_length_m);
  const double f = w.f_per_H_N_m * q.wave_height_m;
  std::printf("chi 0: X_wave swing %.0f N (max %.0f, min %.0f), surge-model f %.0f N\n", 0.5 * (xmax - xmin), xmax,
              xmin, f);
  EXPECT_NEAR(0.5 * (xmax - xmin) / f, 1.0, 0.35);
}

TEST(QuasiSteady, PaperCaseTrendsFrom20To40Degrees) {
  // Paper, section 5.2: at 40 deg the thrust falls (U = c / cos chi is higher), so -Delta X
  // grows, the equilibrium moves back from the trough towards the quarter-wave point
  // (0.43 -> 0.35 in the paper) and the wave moment grows. The paper's steering moment
  // shrinks with the thrust; broach's default "jet_momentum" side force does not depend on
  // the inflow (waterjet.hpp), so here it may only stay equal (docs/quasi-steady.md).
  QuasiSteadyRequest r;
  r.headings_rad = {20 * kDeg, 40 * kDeg};
  r.points = 24;
  const QuasiSteadyResult q = quasi_steady(testing::knrm_craft(), r);
  const auto& h20 = q.headings[0];
  const auto& h40 = q.headings[1];
  for (const auto* h : {&h20, &h40})
    for (const auto& p : h->points) EXPECT_TRUE(p.converged) << h->heading_rad / kDeg << " " << p.xi_over_lambda;
  EXPECT_GT(h20.resistance_N - h20.thrust_N, 0);
  EXPECT_GT(h40.resistance_N - h40.thrust_N, h20.resistance_N - h20.thrust_N);
  ASSERT_NE(h20.stable(), nullptr);
  const double xi20 = h20.stable()->xi_over_lambda;
  EXPECT_GT(xi20, 0.0);
  EXPECT_LT(xi20, 0.5);
  // The paper's Figure 17 has a stable surge equilibrium at 40° too, nearer the quarter
  // point (ξ/λ 0.35 against 0.43 at 20°), where the wave yaw moment exceeds the steering's.
  ASSERT_NE(h40.stable(), nullptr);
  EXPECT_LT(h40.stable()->xi_over_lambda, xi20);
  EXPECT_LE(h40.stable()->N_steer_Nm, h20.stable()->N_steer_Nm * (1 + 1e-9));
  EXPECT_GT(std::abs(h40.stable()->N_wave_Nm), std::abs(h20.stable()->N_wave_Nm));
  EXPECT_GT(std::abs(h40.stable()->N_wave_Nm), h40.stable()->N_steer_Nm);
  std::printf("stable xi/lambda: 20 deg %.3f (|N_wave| %.0f, |N_steer| %.0f), 40 deg %.3f (|N_wave| %.0f, |N_steer| %.0f)\n",
              xi20, std::abs(h20.stable()->N_wave_Nm), h20.stable()->N_steer_Nm, h40.stable()->xi_over_lambda,
              std::abs(h40.stable()->N_wave_Nm), h40.stable()->N_steer_Nm);
}

}  // namespace
}  // namespace broach

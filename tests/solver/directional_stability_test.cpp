// Straight-line stability of the whole craft (solver/directional_stability.hpp).
#include "solver/directional_stability.hpp"

#include <gtest/gtest.h>

#include "knrm_craft.hpp"
#include "solver/forces/manoeuvring.hpp"
#include "solver/forces/slender_body_hull.hpp"

namespace broach {
namespace {
using testing::calm_state;
using testing::knrm_case;

const Manoeuvring* clarke_model(const Craft& craft) {
  for (const auto& f : craft.forces)
    if (f->name() == "manoeuvring") return dynamic_cast<const Manoeuvring*>(f.get());
  return nullptr;
}

// With the Clarke hull model the sway and yaw slopes of the whole craft are Clarke's: no
// other model of the bare craft has a linear v term in calm water at zero nozzle angle
// (cross-flow drag is v|v|), so the central differences recover Y'_v, N'_v to 1e-6. In r
// the twin jets add a yaw damping (the inflow u - r y differs port and starboard, and so
// does their thrust): Y'_r to 1e-6, N'_r within 0.5%, and C' is Clarke's criterion of them.
TEST(DirectionalStability, WholeCraftSlopesAreTheHullModelsDerivatives) {
  // The hull model's section at its defaults: source clarke1983.
  const Case c = with_force_models(knrm_case(), [](ForceModelSections& f) { f.manoeuvring = ManoeuvringConfig{}; });
  const BuiltCraft b = build_craft_model(c, "bare", testing::cached(30));
  const Manoeuvring* m = clarke_model(b.craft);
  ASSERT_NE(m, nullptr);
  const DirectionalStability d = directional_stability(b.craft, calm_state(b, 0.4), b.geometry.B_wl_m);
  const HullDerivatives& h = m->derivatives();
  EXPECT_NEAR(d.Yv_p, h.Yv, 1e-6);
  EXPECT_NEAR(d.Yr_p, h.Yr, 1e-6);
  EXPECT_NEAR(d.Nv_p, h.Nv, 1e-6);
  EXPECT_NEAR(d.Nr_p / h.Nr, 1.0, 0.005);
  EXPECT_LT(d.Nr_p, h.Nr);  // the jets damp yaw
  EXPECT_NEAR(d.C_p, d.Yv_p * d.Nr_p - d.Nv_p * (d.Yr_p - d.m_p), 1e-15);
  EXPECT_NEAR(d.C_p / (h.Yv * h.Nr - h.Nv * (h.Yr - d.m_p)), 1.0, 0.01);
  EXPECT_NEAR(d.x_clp_m / b.craft.Lpp_m, h.Nv / h.Yv, 1e-5);
}

// With the slender-body hull (the case's default) the whole craft's Y_v, N_v are the
// model's -U a_T and -U (x_T a_T + M22) (slender_body_hull.hpp), to 3e-5 relative (the
// cross-flow drag's central-difference residual C dv is 1e-5 of this smaller Y_v).
TEST(DirectionalStability, WholeCraftSlopesAreTheSlenderBodyDerivatives) {
  const BuiltCraft& b = testing::knrm_craft(30);
  const SlenderBodyHull* h = nullptr;
  for (const auto& f : b.craft.forces)
    if (auto* p = dynamic_cast<const SlenderBodyHull*>(f.get())) h = p;
  ASSERT_NE(h, nullptr) << "the KNRM case names the slender_body hull model";
  const CalmWaterState calm = calm_state(b, 0.4);
  const DirectionalStability d = directional_stability(b.craft, calm, b.geometry.B_wl_m);
  const double u = calm.speed_mps * std::cos(calm.trim_rad);
  const LinearLateralDerivatives e = h->derivatives(u);
  EXPECT_NEAR(d.Yv / e.Yv, 1.0, 3e-5);
  EXPECT_NEAR(d.Nv / e.Nv, 1.0, 3e-5);
  EXPECT_NEAR(d.Yr / e.Yr, 1.0, 3e-5);
}

// Skegs near the transom add lateral force aft of G: the skeg variant must be more stable
// (larger C', centre of lateral pressure further aft) than the bare hull, for either hull
// model.
TEST(DirectionalStability, SkegsMoveTheLateralCentreAftAndRaiseTheCriterion) {
  for (const char* source : {"clarke1983", "slender_body"}) {
    const Case c = with_force_models(knrm_case(), [&](ForceModelSections& f) {
      f.manoeuvring = ManoeuvringConfig{};
      f.manoeuvring.source = source == std::string("clarke1983") ? HullLateralSource::clarke1983
                                                                 : HullLateralSource::slender_body;
    });
    const BuiltCraft bare = build_craft_model(c, "bare", testing::cached(30));
    const BuiltCraft skegs = build_craft_model(c, "skegs", testing::cached(30));
    const auto ds = [](const BuiltCraft& b) {
      return directional_stability(b.craft, testing::calm_state(b, 0.4), b.geometry.B_wl_m);
    };
    const DirectionalStability a = ds(bare), s = ds(skegs);
    EXPECT_GT(s.C_p, a.C_p) << source;
    EXPECT_LT(s.x_clp_m, a.x_clp_m) << source;
  }
}

}  // namespace
}  // namespace broach

namespace broach {
namespace {
// The spiral test agrees with the linear criterion: the bare craft (C' < 0) held at zero
// nozzle angle after a 1 deg/s yaw kick settles into a steady turn in the kick's sense;
// with an injected N'_v = +0.05 (corrections.hpp) that makes C' > 0 it returns to a
// straight course (|r| below 1% of the kick after 100 s).
TEST(SpiralTest, UnstableCraftSettlesIntoATurnAndAStabilisedOneReturnsStraight) {
  constexpr double deg = 3.14159265358979323846 / 180;
  for (bool stabilised : {false, true}) {
    const Case c = with_force_models(testing::knrm_case(), [&](ForceModelSections& f) {
      f.autopilot.enabled = false;
      if (stabilised) f.corrections.terms = {CorrectionTerm{CorrectionDof::N, Regressor::v, 0.05}};
    });
    const BuiltCraft b = build_craft_model(c, "bare", testing::cached(30));
    const CalmWaterState calm = testing::calm_state(b, 0.4);
    const DirectionalStability d = directional_stability(b.craft, calm, b.geometry.B_wl_m);
    const SpiralResult s = spiral_test(b.craft, calm, 1.0 * deg);
    EXPECT_EQ(d.stable(), stabilised);
    if (stabilised) {
      EXPECT_LT(std::abs(s.final_yaw_rate_rad_s), 0.01 * deg);
    } else {
      EXPECT_GT(s.final_yaw_rate_rad_s, 0.5 * deg);
      EXPECT_LT(s.turning_radius_m, 20 * b.craft.Lpp_m);
    }
  }
}

TEST(SpiralTest, RefusesACraftWhoseAutopilotSteers) {
  const BuiltCraft& b = testing::knrm_craft(30);
  EXPECT_THROW(spiral_test(b.craft, testing::calm_state(b, 0.4), 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace broach

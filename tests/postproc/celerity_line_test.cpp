// The U0 = c line of Figures 11, 12, 15 and 16: the calm-water speed U0 = Fr sqrt(g Lpp)
// equals the deep-water celerity c = sqrt(g λ / 2π), λ = (λ/L) Lpp, where
// Fr = sqrt((λ/L) / 2π), whatever Lpp and g.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "postproc/maps.hpp"
#include "postproc/run_params.hpp"
#include "solver/core/input_error.hpp"

namespace broach::postproc {
namespace {

nlohmann::json knrm_json() {
  std::ifstream in(BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json");
  return nlohmann::json::parse(in);
}

TEST(CelerityLine, FroudeOfCalmSpeedEqualToCelerityIsSqrtOfLambdaOverLOverTwoPi) {
  const double two_pi = 2 * std::acos(-1.0);
  EXPECT_NEAR(celerity_froude(1.0), 0.398942280401433, 1e-14);  // 1/sqrt(2π)
  EXPECT_NEAR(celerity_froude(1.2), 0.437019372236831, 1e-14);  // Figure 12 and 16: λ/L = 1.2
  EXPECT_NEAR(celerity_froude(2.0), 0.564189583547756, 1e-14);  // 1/sqrt(π)
  for (double g : {9.81, 9.80665})
    for (double L : {1.0, 1.2, 1.6, 2.0}) {
      nlohmann::json c = knrm_json();
      c["environment"]["g_m_s2"] = g;
      const double Lpp = c["hull"]["Lpp_m"].get<double>();
      const sweep::RunConstants k = constants_from_case(c.dump(), {"bare", celerity_froude(L), 0.06, L, 0});
      EXPECT_NEAR(k.calm_speed_mps, k.celerity_mps, 1e-12);
      EXPECT_NEAR(k.celerity_mps, std::sqrt(g * L * Lpp / two_pi), 1e-12);
      EXPECT_EQ(k.wave_length_m, L * Lpp);
    }
}

TEST(CelerityLine, OnALambdaPlaneItFollowsTheFormulaAndOnASteepnessPlaneItIsConstant) {
  Plane p;
  p.axis = PlaneAxis::lambda_over_L;
  p.x_values = {1.0, 1.5, 2.0};
  const auto [x, Fr] = celerity_line(p, 11);
  ASSERT_EQ(x.size(), 11u);
  EXPECT_DOUBLE_EQ(x.front(), 1.0);
  EXPECT_DOUBLE_EQ(x.back(), 2.0);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(Fr[i], celerity_froude(x[i]));
  Plane h;
  h.axis = PlaneAxis::H_over_lambda;
  h.fixed = 1.2;
  h.x_values = {0.03, 0.06, 0.09, 0.12};
  const auto [hx, hFr] = celerity_line(h);
  ASSERT_EQ(hx.size(), 2u);
  EXPECT_DOUBLE_EQ(hx[0], 0.03);
  EXPECT_DOUBLE_EQ(hx[1], 0.12);
  EXPECT_DOUBLE_EQ(hFr[0], celerity_froude(1.2));
  EXPECT_DOUBLE_EQ(hFr[1], celerity_froude(1.2));
}

// A store written before runs carried their constants: they come from the stored case,
// read as the solver reads it (g required, δmax 23° of Table 4 by default).
TEST(CelerityLine, RunsStoredWithoutConstantsTakeThemFromTheStoredCase) {
  nlohmann::json c = knrm_json();
  c["environment"]["g_m_s2"] = 9.8;
  c["autopilot"]["max_deflection_deg"] = 25;
  const sweep::RunPoint at{"bare", 0.4, 0.06, 1.2, 20};
  const sweep::RunConstants k = constants_from_case(c.dump(), at);
  EXPECT_EQ(k.Lpp_m, c["hull"]["Lpp_m"].get<double>());
  EXPECT_EQ(k.g_m_s2, 9.8);
  EXPECT_DOUBLE_EQ(k.max_deflection_rad, 25 * classify::kPi / 180);
  c.erase("autopilot");
  const sweep::RunConstants d = constants_from_case(c.dump(), at);
  EXPECT_DOUBLE_EQ(d.max_deflection_rad, 23 * classify::kPi / 180);  // Table 4
  c["environment"].erase("g_m_s2");
  EXPECT_THROW(constants_from_case(c.dump(), at), InputError);
  EXPECT_THROW(constants_from_case("not json", at), InputError);
}

}  // namespace
}  // namespace broach::postproc

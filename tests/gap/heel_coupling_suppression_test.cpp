// The paper's heel-coupling suppression (section 4, Figure 10): the model's own sway force
// and yaw moment due to heel are cancelled by injected Y_phi, Y_phiaphi, N_phi, N_phiaphi,
// fitted to minus the model's heel response; the dashed lines of Figure 10 (Fr 0.50) are
// ~0 up to 10 deg.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "gap_fixture.hpp"

namespace broach::gap {
namespace {
using testing::knrm_rig;

TEST(HeelCouplingSuppression, CancelsSwayForceAndYawMomentDueToHeelUpToTenDegrees) {
  CaptiveRig& rig = knrm_rig();
  const std::vector<double> phis{-10, -7.5, -5, -2.5, 2.5, 5, 7.5, 10};
  const auto terms = heel_coupling_suppression(rig, 0.5, phis);
  TestTable plan;
  plan.type = TestType::heel;
  for (double p : phis) plan.points.push_back({{0.5, p}, {}, {}, 0});
  const TestTable before = rig.measure_table(plan);
  rig.set_extra_terms(terms);
  const TestTable after = rig.measure_table(plan);
  rig.set_extra_terms({});
  double max_before_Y = 0, max_before_N = 0, max_after_Y = 0, max_after_N = 0;
  for (std::size_t i = 0; i < phis.size(); ++i) {
    max_before_Y = std::max(max_before_Y, std::abs(before.value(i, "Yp")));
    max_before_N = std::max(max_before_N, std::abs(before.value(i, "Np")));
    max_after_Y = std::max(max_after_Y, std::abs(after.value(i, "Yp")));
    max_after_N = std::max(max_after_N, std::abs(after.value(i, "Np")));
  }
  std::cout << "  ";
  for (const auto& t : terms) std::cout << t.name() << " = " << t.coefficient << "  ";
  std::cout << "\n  max |Y'| " << max_before_Y << " -> " << max_after_Y << ", max |N'| " << max_before_N
            << " -> " << max_after_N << "\n";
  // The model does respond to heel (otherwise there is nothing to suppress) ...
  EXPECT_GT(max_before_Y, 1e-5);
  EXPECT_GT(max_before_N, 1e-5);
  // ... and phi plus phi|phi| cancel it up to 10 deg, as the dashed lines of Figure 10
  // (~0). The linear term alone left about 20 % (the response grows about as phi|phi|);
  // what is left now is the response's higher odd powers: measured 4.9 % (Y') and 4.3 %
  // (N') of the model's own (tolerance 8 %), and against the sway force of a 10 deg drift
  // (Y' ~ 0.022) 0.024 % (tolerance 0.05 %).
  EXPECT_LT(max_after_Y, 0.08 * max_before_Y);
  EXPECT_LT(max_after_N, 0.08 * max_before_N);
  const double Y_drift_10 = std::abs(rig.measure(TestType::steady_drift, {0.5, 10.0, 0.0}).values[1]);
  EXPECT_LT(max_after_Y, 0.0005 * Y_drift_10);
  // The coefficients oppose the model's own response: heel to starboard gives the model a
  // starboard turning moment (N' > 0, as the paper's solid lines), so the correction of
  // N at +10 deg is negative.
  ASSERT_EQ(terms.size(), 4u);
  EXPECT_EQ(terms[2].name(), "N_phi");
  EXPECT_EQ(terms[3].name(), "N_phiaphi");
  const double phi10 = 10 * std::numbers::pi / 180;
  EXPECT_LT((terms[2].coefficient * phi10 + terms[3].coefficient * phi10 * phi10) *
                before.value(phis.size() - 1, "Np"),
            0);
}

}  // namespace
}  // namespace broach::gap

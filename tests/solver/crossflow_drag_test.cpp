// Cross-flow drag (solver/forces/crossflow_drag.hpp) against closed-form strip integrals.
#include "solver/forces/crossflow_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "solver/core/input_error.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {

// A lateral plane from x = -a to x = b (body frame) with stations carrying `draft(x)`.
CraftGeometry plane(double a, double b, int n, double (*draft)(double), double zG_above = 0.8) {
  CraftGeometry g;
  g.Lpp_m = a + b;
  g.B_wl_m = 4;
  g.T_m = draft(0);
  g.zG_above_water_m = zG_above;
  for (int i = 0; i < n; ++i) {
    const double x = -a + (a + b) * i / (n - 1);
    g.stations.push_back({x, draft(x), 2.0, 0});
  }
  return g;
}
double constant_draft(double) { return 1.2; }
double tapered_draft(double x) { return 1.0 + 0.03 * x; }

Wrench evaluate(const ForceModel& m, double u, double v, double r) {
  MotionState s;
  s.velocity_b = {u, v, 0};
  s.omega_b = {0, 0, r};
  Controls c;
  SharedEvaluation shared;
  ForceInput in;
  in.state = &s;
  in.controls = &c;
  in.shared = &shared;
  return m.evaluate(in, nullptr);
}

constexpr double rho = 1025, cd = 1.1;

// Pure sway of a rectangular lateral plane (constant T, C_D, length L symmetric about G):
//   Y = -1/2 rho C_D T L v|v|,  N = 0 (fore-aft symmetric),  K = -z Y with z = z_wl + T/2.
// Exact integration, tolerance 1e-12 relative.
TEST(CrossflowDragRectangle, PureSwayIsHalfRhoCdTLvAbsV) {
  CrossflowDrag m({cd}, plane(9, 9, 5, constant_draft), Environment{rho});
  const double T = 1.2, L = 18, v = 0.8;
  const Wrench w = evaluate(m, 5, v, 0);
  const double Y = -0.5 * rho * cd * T * L * v * std::abs(v);
  EXPECT_NEAR(w.force_b.y() / Y, 1.0, 1e-12);
  EXPECT_NEAR(w.moment_b.z() / std::abs(Y), 0.0, 1e-12);
  EXPECT_NEAR(w.moment_b.x() / (-(0.8 + 0.6) * Y), 1.0, 1e-12);
  // Drift to port reverses the force.
  EXPECT_NEAR(evaluate(m, 5, -v, 0).force_b.y() / -Y, 1.0, 1e-12);
}

// Pure yaw rotation of a rectangular plane from -a to b:
//   Y = -1/2 rho C_D T r|r| int x|x| dx   = -1/2 rho C_D T r|r| (b^3 - a^3)/3
//   N = -1/2 rho C_D T r|r| int x^2|x| dx = -1/2 rho C_D T r|r| (a^4 + b^4)/4
// With three stations only, the split at x = 0 and Gauss-Legendre make it exact:
// tolerance 1e-12 relative.
TEST(CrossflowDragRectangle, PureYawIsIntegralOfXAbsX) {
  const double a = 7, b = 11, T = 1.2, r = -0.15;
  CrossflowDrag m({cd}, plane(a, b, 3, constant_draft), Environment{rho});
  const Wrench w = evaluate(m, 0, 0, r);
  const double q = 0.5 * rho * cd * T * r * std::abs(r);
  EXPECT_NEAR(w.force_b.y() / (-q * (b * b * b - a * a * a) / 3), 1.0, 1e-12);
  EXPECT_NEAR(w.moment_b.z() / (-q * (a * a * a * a + b * b * b * b) / 4), 1.0, 1e-12);
}

// Tapered draft with a zero of v + x r inside the hull: against a brute-force midpoint
// rule on 200000 strips of the defining integrals (tolerance 1e-7 relative).
TEST(CrossflowDragIntegral, TaperedDraftWithFlowReversalMatchesBruteForce) {
  const double a = 8, b = 10, v = 0.3, r = 0.1;  // v + x r = 0 at x = -3
  const double zwl = 0.8;
  CrossflowDrag m({cd}, plane(a, b, 7, tapered_draft, zwl), Environment{rho});
  const int n = 200000;
  double Y = 0, N = 0, K = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -a + (a + b) * (i + 0.5) / n, dx = (a + b) / n;
    const double T = tapered_draft(x), w = v + x * r;
    const double dY = -0.5 * rho * cd * T * std::abs(w) * w * dx;
    Y += dY;
    N += x * dY;
    K += -(zwl + T / 2) * dY;
  }
  const Wrench w = evaluate(m, 6, v, r);
  EXPECT_NEAR(w.force_b.y() / Y, 1.0, 1e-7);
  EXPECT_NEAR(w.moment_b.z() / N, 1.0, 1e-7);
  EXPECT_NEAR(w.moment_b.x() / K, 1.0, 1e-7);
}

// Drag only dissipates: the power Y v + N r = -1/2 rho C_D int T |v + x r|^3 dx <= 0.
TEST(CrossflowDragEnergy, SwayYawPowerNeverPositive) {
  CrossflowDrag m({cd}, plane(8, 10, 9, tapered_draft), Environment{rho});
  for (double v : {-1.0, -0.2, 0.0, 0.4, 1.3})
    for (double r : {-0.3, -0.05, 0.0, 0.02, 0.2}) {
      const Wrench w = evaluate(m, 4, v, r);
      EXPECT_LE(w.force_b.y() * v + w.moment_b.z() * r, 1e-12) << v << " " << r;
    }
}

// Straight steady running: no cross flow, no force.
TEST(CrossflowDragStraightRunning, NoForceWithoutDriftOrYaw) {
  CrossflowDrag m({}, plane(8, 10, 9, tapered_draft), Environment{rho});
  EXPECT_EQ(evaluate(m, 12, 0, 0).vector().norm(), 0.0);
  EXPECT_EQ(evaluate(m, 0, 0, 0).vector().norm(), 0.0);
}

TEST(CrossflowDragConfigParse, RejectsOutOfRangeAndUnknownKeysWithPath) {
  InputIssues issues;
  const auto j = nlohmann::json::parse(R"({"cd": 4.0, "CD": 1})");
  JsonReader r(j, "/manoeuvring/crossflow_drag", issues);
  parse_crossflow_drag_config(r);
  ASSERT_EQ(issues.size(), 2u);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "/manoeuvring/crossflow_drag/cd");
    EXPECT_EQ(e.issues()[1].where, "/manoeuvring/crossflow_drag/CD");
  }
}

}  // namespace
}  // namespace broach

// Equations of motion of the whole craft: free decay against the linear modal periods,
// energy conservation, calm-water running, and a free-sailing run.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <numbers>

#include "knrm_craft.hpp"
#include "solver/forces/radiation_damping.hpp"
#include "solver/simulation.hpp"
#include <cstring>
#include <iostream>

namespace broach {
namespace {
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

// The KNRM case built with only the force models named (its "force_models" list).
BuiltCraft knrm_with_only(const Case& c, std::vector<std::string> models) {
  return build_craft_model(with_force_models(c, [&](ForceModelSections& f) { f.models = std::move(models); }),
                           "bare", testing::cached());
}

// Hydrostatic stiffness about G in the body frame (z down, pitch bow up) for heave, roll,
// pitch, from the waterplane of the rest equilibrium:
//   C33 = rho g A_wp, C35 = C53 = -rho g A_wp x_f, C44 = rho g V GM_T,
//   C55 = rho g V GM_L + rho g A_wp x_f^2, x_f the waterplane centroid ahead of G.
Eigen::Matrix<double, 6, 6> hydrostatic_stiffness(const CraftGeometry& g, double rho_g) {
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  const double A = g.rest.hs.waterplane_area_m2, xf = g.rest.hs.waterplane_centroid_w.x();
  C(2, 2) = rho_g * A;
  C(2, 4) = C(4, 2) = -rho_g * A * xf;
  C(3, 3) = rho_g * g.volume_m3 * g.rest.GM_T_m;
  C(4, 4) = rho_g * g.volume_m3 * g.rest.GM_L_m + rho_g * A * xf * xf;
  return C;
}

struct Mode {
  double period_s;
  Eigen::Matrix<std::complex<double>, 12, 1> vec;  // (x, xdot)
  std::complex<double> lambda;
};

// Oscillatory modes of M x'' + B x' + C x = 0 (state space), the closed form the decay
// periods are checked against.
std::vector<Mode> linear_modes(const Matrix6d& M, const Matrix6d& B, const Matrix6d& C) {
  Eigen::Matrix<double, 12, 12> S = Eigen::Matrix<double, 12, 12>::Zero();
  const Matrix6d Minv = M.inverse();
  S.topRightCorner<6, 6>() = Matrix6d::Identity();
  S.bottomLeftCorner<6, 6>() = -Minv * C;
  S.bottomRightCorner<6, 6>() = -Minv * B;
  Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(S);
  std::vector<Mode> modes;
  for (int i = 0; i < 12; ++i) {
    const auto l = es.eigenvalues()(i);
    if (l.imag() > 1e-6) modes.push_back({2 * pi / l.imag(), es.eigenvectors().col(i), l});
  }
  return modes;
}

// Period from successive upward zero crossings (linear interpolation) of y(t) - mean.
double measured_period(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> up;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < 0 && y[i] >= 0) up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
  if (up.size() < 3) return std::nan("");
  return (up.back() - up.front()) / (up.size() - 1);
}

// Free heave, pitch and roll decay of the craft at rest, each started in one linear mode
// of the (M + A, B, C) system, must oscillate at that mode's damped period within 3%
// (docs/validation.md, Motions). Reference: the eigenvalues of the linearised equations of
// motion with the hydrostatic stiffness from the waterplane and the mass plus Rankine
// added mass.
TEST(FreeDecay, HeavePitchRollPeriodsMatchLinearModesWithin3Percent) {
  // Hydrostatics and the constant radiation model's damping only.
  const BuiltCraft b = knrm_with_only(testing::knrm_case_constant_radiation(), {"froude_krylov", "radiation"});
  const Craft& craft = b.craft;
  const double rho_g = craft.rho_kg_m3 * craft.g_m_s2;
  const Matrix6d M = craft.body.total_mass();
  Matrix6d B = Matrix6d::Zero();
  for (const auto& f : craft.forces)
    if (auto* rd = dynamic_cast<const RadiationDamping*>(f.get())) {
      B(2, 2) = rd->coefficients()(0);
      B(3, 3) = rd->coefficients()(1);
      B(4, 4) = rd->coefficients()(2);
    }
  const Matrix6d C = hydrostatic_stiffness(b.geometry, rho_g);
  const auto modes = linear_modes(M, B, C);
  ASSERT_EQ(modes.size(), 3u);
  const double z_rest = -b.geometry.zG_above_water_m, trim_rest = b.geometry.rest.pose.trim_rad;
  for (const Mode& m : modes) {
    // The dominant coordinate of the mode: heave (2), roll (3) or pitch (4).
    Eigen::Vector3d weight(std::abs(m.vec(2)), std::abs(m.vec(3)) * 2.5, std::abs(m.vec(4)) * 4.6);
    int dof = 2;
    weight.maxCoeff(&dof);
    dof += 2;
    // Start on the mode: x0 = eps Re(v), x0' = eps Re(lambda v), 1 cm or 0.5 deg amplitude.
    const double amp = dof == 2 ? 0.01 : 0.5 * pi / 180;
    const double eps = amp / std::abs(m.vec(dof));
    Eigen::Matrix<double, 6, 1> x0, v0;
    for (int i = 0; i < 6; ++i) {
      x0(i) = eps * m.vec(i).real();
      v0(i) = eps * (m.lambda * m.vec(i)).real();
    }
    MotionState s;
    s.position_e = Vector3d(x0(0), x0(1), z_rest + x0(2));
    s.euler_rad = Vector3d(x0(3), trim_rest + x0(4), x0(5));
    s.velocity_b = v0.head<3>();
    s.omega_b = v0.tail<3>();
    RunConditions cond;
    cond.initial_state = &s;
    RunSettings set;
    set.duration_s = 5 * m.period_s;
    set.dt_s = m.period_s / 200;
    set.ramp_steps = 0;
    const RunResult r = simulate(craft, cond, set);
    ASSERT_EQ(r.status, RunStatus::completed);
    const Channel ch = dof == 2 ? Channel::z_e : dof == 3 ? Channel::roll : Channel::pitch;
    std::vector<double> y = r.trace.column(ch);
    const double rest = dof == 2 ? z_rest : dof == 3 ? 0.0 : trim_rest;
    for (double& v : y) v -= rest;
    const double T = measured_period(r.trace.column(Channel::t), y);
    std::cout << "decay dof " << dof << ": linear " << m.period_s << " s, simulated " << T << " s\n";
    EXPECT_NEAR(T / m.period_s, 1.0, 0.03) << "mode dominated by dof " << dof << ": linear "
                                           << m.period_s << " s, simulated " << T << " s";
  }
}

// With damping, thrust and resistance off, the craft floating in calm water conserves
// E = 1/2 nu^T (M + A) nu - m g z_G + rho g V z_B (z down), the hydrostatic force being
// conservative and C_RB doing no work. RK4 at dt = 0.01 s over 20 s: relative drift of the
// oscillation energy below 1e-4.
TEST(EnergyConservation, UndampedCraftKeepsItsEnergyToIntegratorAccuracy) {
  const BuiltCraft b = knrm_with_only(testing::knrm_case(), {"froude_krylov"});  // hydrostatics only
  const Craft& craft = b.craft;
  const double rho = craft.rho_kg_m3, g = craft.g_m_s2;
  const Matrix6d M = craft.body.total_mass();
  const Mesh& mesh_h = b.model.mesh_h;
  HydrostaticsEvaluator hyd(mesh_h);
  auto energy = [&](const RunResult& r, std::size_t i) {
    Vector6d nu;
    nu << r.trace(i, Channel::u), r.trace(i, Channel::v), r.trace(i, Channel::w), r.trace(i, Channel::p),
        r.trace(i, Channel::q), r.trace(i, Channel::r);
    FloatingPose pose;
    pose.G_h = b.model.G_h;
    pose.heel_rad = r.trace(i, Channel::roll);
    pose.trim_rad = r.trace(i, Channel::pitch);
    pose.zG_w_m = -r.trace(i, Channel::z_e);
    const Hydrostatics hs = hyd.evaluate(pose.X_wh());
    const double zB_e = -hs.B_w.z();
    return 0.5 * nu.dot(M * nu) - craft.body.mass_kg * g * r.trace(i, Channel::z_e) +
           rho * g * hs.volume_m3 * zB_e;
  };
  MotionState s;
  s.position_e = Vector3d(0, 0, -b.geometry.zG_above_water_m + 0.05);
  s.euler_rad = Vector3d(5 * pi / 180, b.geometry.rest.pose.trim_rad + 1 * pi / 180, 0);
  s.omega_b = Vector3d(0.02, 0, 0);
  RunConditions cond;
  cond.initial_state = &s;
  RunSettings set;
  set.duration_s = 20;
  set.dt_s = 0.01;
  set.ramp_steps = 0;
  const RunResult r = simulate(craft, cond, set);
  ASSERT_EQ(r.status, RunStatus::completed);
  // Reference: energy of the rest state.
  MotionState rest;
  rest.position_e = Vector3d(0, 0, -b.geometry.zG_above_water_m);
  rest.euler_rad = Vector3d(0, b.geometry.rest.pose.trim_rad, 0);
  RunConditions rc;
  rc.initial_state = &rest;
  RunSettings one = set;
  one.duration_s = set.dt_s;
  const double E_rest = energy(simulate(craft, rc, one), 0);
  const double E0 = energy(r, 0) - E_rest;
  ASSERT_GT(E0, 0);
  double worst = 0;
  for (std::size_t i = 0; i < r.trace.rows.size(); ++i)
    worst = std::max(worst, std::abs(energy(r, i) - E_rest - E0) / E0);
  std::cout << "energy drift " << worst << " of " << E0 << " J\n";
  EXPECT_LT(worst, 1e-4) << "oscillation energy " << E0 << " J";
}

// Calm water at the calm-water jet setting: the run holds the speed within 0.5% and the
// attitude of `broach calm` (sinkage within 1 cm, trim within 0.05 deg) over 60 s.
TEST(CalmWaterRun, HoldsTheEquilibriumSpeedAndAttitude) {
  const BuiltCraft& b = testing::knrm_craft();
  const CalmWaterState cs = testing::calm_state(b, 0.4);
  const RunConditions cond = free_sailing_conditions(b.craft, cs, 0.0, 1.2, 0.0);
  RunSettings set;
  set.duration_s = 60;
  const RunResult r = simulate(b.craft, cond, set);
  ASSERT_EQ(r.status, RunStatus::completed);
  for (std::size_t i = 0; i < r.trace.rows.size(); ++i) {
    ASSERT_NEAR(r.trace(i, Channel::u_wave) / cs.speed_mps, 1.0, 5e-3) << "t " << r.trace(i, Channel::t);
    ASSERT_NEAR(r.trace(i, Channel::z_e), cs.z_G_e_m, 0.01);
    ASSERT_NEAR(r.trace(i, Channel::pitch), cs.trim_rad, 0.05 * pi / 180);
  }
}

// The autopilot's limits (Table 4: |delta| <= 23 deg, |delta_dot| <= 10 deg/s) are never
// exceeded, here in a run that saturates the nozzle (stern-quartering, steep waves).
TEST(Autopilot, NozzleLimitsAreNeverExceededInABroachingRun) {
  const BuiltCraft& b = testing::knrm_craft();
  const CalmWaterState cs = testing::calm_state(b, 0.4);
  const RunConditions cond = free_sailing_conditions(b.craft, cs, 0.06, 1.2, 20 * pi / 180);
  RunSettings set;
  set.duration_s = 40;
  const RunResult r = simulate(b.craft, cond, set);
  const auto nozzle = r.trace.column(Channel::nozzle);
  const auto t = r.trace.column(Channel::t);
  double max_abs = 0;
  for (std::size_t i = 0; i < nozzle.size(); ++i) {
    max_abs = std::max(max_abs, std::abs(nozzle[i]));
    EXPECT_LE(std::abs(nozzle[i]), 23 * pi / 180 + 1e-12);
    if (i > 0) {
      EXPECT_LE(std::abs(nozzle[i] - nozzle[i - 1]), 10 * pi / 180 * (t[i] - t[i - 1]) + 1e-12);
    }
  }
  EXPECT_NEAR(max_abs, 23 * pi / 180, 1e-9) << "the run should saturate the nozzle";
}

// Free sailing at Fr 0.40, H/lambda 0.06, lambda/L 1.2, heading 0 stays upright for 100 s
// (docs/validation.md, Motions), and the same inputs give bitwise identical traces.
TEST(FreeSailing, FollowingSeasRunStaysUprightAndIsBitwiseReproducible) {
  const BuiltCraft& b = testing::knrm_craft();
  const CalmWaterState cs = testing::calm_state(b, 0.4);
  const RunConditions cond = free_sailing_conditions(b.craft, cs, 0.06, 1.2, 0.0);
  const RunSettings set;  // 100 s, the paper's step rule, 25 ramp steps
  const RunResult r1 = simulate(b.craft, cond, set);
  ASSERT_EQ(r1.status, RunStatus::completed) << r1.message;
  EXPECT_NEAR(r1.end_time_s, 100.0, r1.dt_s);
  for (std::size_t i = 0; i < r1.trace.rows.size(); ++i)
    ASSERT_LT(std::abs(r1.trace(i, Channel::roll)), 10 * pi / 180);
  const RunResult r2 = simulate(b.craft, cond, set);
  ASSERT_EQ(r1.trace.rows.size(), r2.trace.rows.size());
  EXPECT_EQ(0, std::memcmp(r1.trace.rows.data(), r2.trace.rows.data(),
                           r1.trace.rows.size() * sizeof(r1.trace.rows[0])));
}

}  // namespace
}  // namespace broach

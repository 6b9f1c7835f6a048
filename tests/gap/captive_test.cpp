// The virtual captive tests measure what the model says they measure (gap/captive.hpp):
// the hydrodynamic wrench on the restrained craft, tare removed, with the added-mass
// reaction -A nudot in the oscillations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gap_fixture.hpp"
#include "solver/forces/manoeuvring.hpp"

namespace broach::gap {
namespace {
using testing::knrm_rig;
constexpr double kDeg = std::numbers::pi / 180;

const Manoeuvring& hull_model(const CaptiveRig& rig) {
  for (const auto& f : rig.craft().forces)
    if (f->name() == "manoeuvring") return dynamic_cast<const Manoeuvring&>(*f);
  throw std::logic_error("no manoeuvring model");
}

// At vanishing drift only the linear derivatives act (the cross-flow drag is v|v|, zero
// slope; the bare hull has no skegs): Y'/v' -> Y'_v, N'/v' -> N'_v, K'/v' -> K'_v, with
// v' = sin(beta) and the primes of the towing speed (trim changes U_h/U by cos(theta)).
TEST(CaptiveSteadyDrift, SlopeAtSmallDriftIsTheHullsLinearDerivatives) {
  const CaptiveRig& rig = knrm_rig();
  const HullDerivatives& d = hull_model(rig).derivatives();
  const CaptivePoint p = rig.measure(TestType::steady_drift, {0.96, 0.1, 0.0});
  const double vp = std::sin(0.1 * kDeg);
  EXPECT_NEAR(p.values[1] / vp, d.Yv, 0.01 * std::abs(d.Yv));
  EXPECT_NEAR(p.values[2] / vp, d.Kv, 0.01 * std::abs(d.Kv));
  EXPECT_NEAR(p.values[3] / vp, d.Nv, 0.01 * std::abs(d.Nv));
}

// Symmetry of the frame (docs/solver.md): drift to port mirrors drift to starboard.
TEST(CaptiveSteadyDrift, SwayYawAndRollAreOddInDriftAngleAndSurgeEven) {
  const CaptiveRig& rig = knrm_rig();
  const auto a = rig.measure(TestType::steady_drift, {0.5, 6.0, 0.0}).values;
  const auto b = rig.measure(TestType::steady_drift, {0.5, -6.0, 0.0}).values;
  EXPECT_NEAR(a[0], b[0], 1e-9);
  for (int j = 1; j < 4; ++j) EXPECT_NEAR(a[j], -b[j], 1e-9);
  EXPECT_LT(a[1], 0);  // moving to starboard: pushed to port
  EXPECT_GT(a[2], 0);  // ... below G: heels to starboard
}

// Forced sway y = a sin(wt) at low frequency: the quadrature (velocity) part is the
// damping Y'_v a w/U, the in-phase part the added-mass reaction A_22 a w^2 / (1/2 rho U^2 B L).
TEST(CaptiveSwayOscillation, QuadratureIsLinearDampingAndInPhaseIsAddedMass) {
  const CaptiveRig& rig = knrm_rig();
  const double w = 0.126, a = 0.75, Fr = 0.96, U = rig.speed_of(Fr);
  const auto v = rig.measure(TestType::sway_oscillation, {Fr, w, a}).values;
  const double in_phase = v[0] * std::cos(v[1] * kDeg), quad = v[0] * std::sin(v[1] * kDeg);
  const double A22 = rig.craft().body.added_mass_b(1, 1);
  const double q = rig.basis().force_scale() * U * U;
  EXPECT_NEAR(in_phase, A22 * a * w * w / q, 1e-3 * A22 * a * w * w / q);
  const double Yv = hull_model(rig).derivatives().Yv;
  EXPECT_NEAR(quad, Yv * a * w / U, 0.05 * std::abs(Yv * a * w / U));
}

// An injected term shows up in the measurement exactly as its prime definition.
TEST(CaptiveInjection, InjectedHeelCouplingAddsYPhiTimesPhi) {
  CaptiveRig& rig = knrm_rig();
  const CaptivePoint b = rig.measure(TestType::heel, {0.5, 8.0});
  const auto& base = b.values;
  const MotionState& s = b.kinematics.states.at(0);
  // The term uses U_h = |(u, v)| of the body (U cos(theta) at the running trim), the
  // measurement the towing speed U; heave is free, so the vertical part sin(phi) Y of the
  // body force is taken up by buoyancy, whose body-y part leaves cos^2(phi) Y:
  // Y' = c phi cos^2(phi) U_h^2/U^2.
  const double Uh2_U2 = (s.velocity_b.x() * s.velocity_b.x() + s.velocity_b.y() * s.velocity_b.y()) /
                        (b.kinematics.U_mps * b.kinematics.U_mps);
  rig.set_extra_terms({parse_term("Y_phi", -0.003)});
  const auto with = rig.measure(TestType::heel, {0.5, 8.0}).values;
  rig.set_extra_terms({});
  EXPECT_NEAR(with[0] - base[0], -0.003 * 8.0 * kDeg * Uh2_U2 * std::pow(std::cos(8.0 * kDeg), 2), 1e-3 * 0.003 * 8.0 * kDeg);
  // N only through the small shift of the heave equilibrium (Y has a vertical part at heel).
  EXPECT_NEAR(with[2] - base[2], 0, 1e-7);
}

}  // namespace
}  // namespace broach::gap

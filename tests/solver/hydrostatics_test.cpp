// Hydrostatics of meshes cut exactly at a plane, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/primitives.hpp"

namespace broach {
namespace {
using Eigen::Isometry3d;
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

Isometry3d lowered_by(double d) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vector3d(0, 0, -d);
  return X;
}

// Rectangular box L x B x D floating upright at draft T:
// V = LBT, KB = T/2, BM_T = B^2/(12 T), BM_L = L^2/(12 T), A_wp = LB. Exact for a box
// (flat panels), so the tolerance is round-off.
TEST(HydrostaticsBox, VolumeCentroidWaterplaneAndMetacentresAreExact) {
  const double L = 10, B = 4, D = 3, T = 1.3;
  const Mesh box = primitives::box(L, B, D, 0, 0, 7, 5, 4);
  const Hydrostatics h = hydrostatics(box, lowered_by(T));
  EXPECT_NEAR(h.volume_m3, L * B * T, 1e-9);
  EXPECT_NEAR(h.B_h.x(), L / 2, 1e-9);
  EXPECT_NEAR(h.B_h.y(), 0, 1e-9);
  EXPECT_NEAR(h.B_h.z(), T / 2, 1e-9);
  EXPECT_NEAR(h.waterplane_area_m2, L * B, 1e-9);
  EXPECT_NEAR(h.waterplane_centroid_w.x(), L / 2, 1e-9);
  EXPECT_NEAR(h.BM_T_m, B * B / (12 * T), 1e-9);
  EXPECT_NEAR(h.BM_L_m, L * L / (12 * T), 1e-9);
  EXPECT_NEAR(h.wetted_surface_m2, L * B + 2 * T * (L + B), 1e-9);
}

// Free floating box: the equilibrium reproduces the draft, and GM = KB + BM - KG.
TEST(HydrostaticsBox, EquilibriumDraftAndMetacentricHeight) {
  const double L = 10, B = 4, D = 3, T = 1.3, KG = 1.6, rho = 1025;
  const Mesh box = primitives::box(L, B, D, 0, 0, 7, 5, 4);
  const Equilibrium eq = float_at_rest(box, rho * L * B * T, Vector3d(L / 2, 0, KG), rho);
  EXPECT_NEAR(eq.pose.zG_w_m, KG - T, 1e-8);
  EXPECT_NEAR(eq.pose.trim_rad, 0, 1e-9);
  EXPECT_NEAR(eq.GM_T_m, T / 2 + B * B / (12 * T) - KG, 1e-8);
  EXPECT_NEAR(eq.GM_L_m, T / 2 + L * L / (12 * T) - KG, 1e-6);
}

// Wall-sided formula GZ = sin(phi) (GM + BM tan^2(phi) / 2), exact for a box until the
// deck edge immerses or the bilge emerges: tan(phi) <= min(2(D-T), 2T)/B.
TEST(HydrostaticsBox, GZFollowsTheWallSidedFormulaUntilDeckEdgeImmersion) {
  const double L = 10, B = 4, D = 3, T = 1.3, KG = 1.2, rho = 1025;
  const Mesh box = primitives::box(L, B, D, 0, 0, 6, 6, 6);
  const double GM = T / 2 + B * B / (12 * T) - KG, BM = B * B / (12 * T);
  const double phi_max = std::atan(std::min(2 * (D - T), 2 * T) / B);
  std::vector<double> heels;
  for (int i = 0; i <= 8; ++i) heels.push_back(phi_max * i / 8.0);
  const auto gz = gz_curve(box, rho * L * B * T, Vector3d(L / 2, 0, KG), rho, heels);
  for (const auto& p : gz) {
    const double t = std::tan(p.heel_rad);
    EXPECT_NEAR(p.GZ_m, std::sin(p.heel_rad) * (GM + 0.5 * BM * t * t), 1e-7) << p.heel_rad;
  }
}

// The area under the wall-sided GZ curve in closed form: ∫₀^φ sin φ (GM + BM tan²φ / 2) dφ
// = GM (1 − cos φ) + BM (sec φ + cos φ − 2) / 2, against the trapezoidal area of the
// curve computed on the box at 1° steps (error of the rule ~ h² GZ''/12 over the range:
// below 1e-5 m rad here). The maximum of a rising curve is its last point.
TEST(HydrostaticsBox, AreaUnderGZMatchesTheIntegralOfTheWallSidedFormula) {
  const double L = 10, B = 4, D = 3, T = 1.3, KG = 1.2, rho = 1025;
  const Mesh box = primitives::box(L, B, D, 0, 0, 6, 6, 6);
  const double GM = T / 2 + B * B / (12 * T) - KG, BM = B * B / (12 * T);
  const double phi_to = 20 * pi / 180;  // within the wall-sided range (the bilge emerges at 33°)
  std::vector<double> heels;
  for (int d = 0; d <= 20; ++d) heels.push_back(d * pi / 180);
  const auto gz = gz_curve(box, rho * L * B * T, Vector3d(L / 2, 0, KG), rho, heels);
  const double exact = GM * (1 - std::cos(phi_to)) + 0.5 * BM * (1 / std::cos(phi_to) + std::cos(phi_to) - 2);
  EXPECT_NEAR(gz_area_m_rad(gz, phi_to), exact, 1e-5);
  EXPECT_NEAR(gz_area_m_rad(gz, 10 * pi / 180),
              GM * (1 - std::cos(10 * pi / 180)) + 0.5 * BM * (1 / std::cos(10 * pi / 180) + std::cos(10 * pi / 180) - 2),
              1e-5);
  EXPECT_EQ(gz_maximum(gz).heel_rad, heels.back());
}

// TPC and MCT 1 cm of the box from its evaluated hydrostatics: ρ L B / 10⁵ t/cm and
// Δ GM_L / (100 L) t m/cm with GM_L = T/2 + L²/(12 T) − KG (a naval-architecture textbook's
// definitions, e.g. Rawson and Tupper, Basic Ship Theory).
TEST(HydrostaticsBox, TonnesPerCentimetreAndMomentToChangeTrimOfABox) {
  const double L = 10, B = 4, D = 3, T = 1.3, KG = 1.6, rho = 1025;
  const Mesh box = primitives::box(L, B, D, 0, 0, 7, 5, 4);
  const Equilibrium eq = float_at_rest(box, rho * L * B * T, Vector3d(L / 2, 0, KG), rho);
  EXPECT_NEAR(tonnes_per_cm(rho, eq.hs.waterplane_area_m2), rho * L * B / 1e5, 1e-9);
  const double GM_L = T / 2 + L * L / (12 * T) - KG;
  EXPECT_NEAR(moment_to_change_trim_1cm_t_m(rho, eq.hs.volume_m3, eq.GM_L_m, L),
              rho * L * B * T / 1000 * GM_L / (100 * L), 1e-6);
}

// A box heeled so that the water plane cuts the bottom and one side: the wet part is a
// triangular prism (wedge) with legs w (bottom) and h (side): V = L w h / 2, centroid at
// (L/2, -B/2 + w/3, h/3), waterplane area L sqrt(w^2 + h^2). Exact.
TEST(HydrostaticsClipping, InclinedPlaneCutsAnExactWedge) {
  const double L = 6, B = 4, D = 3, w = 2.5, h = 1.7;
  const Mesh box = primitives::box(L, B, D, 0, 0, 5, 7, 3);
  const double norm = std::hypot(h / w, 1.0);
  const Vector3d n(0, (h / w) / norm, 1 / norm);  // plane normal towards the dry side
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(std::atan2(h / w, 1.0), Vector3d::UnitX()).toRotationMatrix();
  ASSERT_NEAR((X.linear().row(2).transpose() - n).norm(), 0, 1e-12);
  X.translation() = Vector3d(0, 0, -n.dot(Vector3d(0, -B / 2, h)));
  const Hydrostatics hs = hydrostatics(box, X);
  EXPECT_NEAR(hs.volume_m3, L * w * h / 2, 1e-9);
  EXPECT_NEAR((hs.B_h - Vector3d(L / 2, -B / 2 + w / 3, h / 3)).norm(), 0, 1e-9);
  EXPECT_NEAR(hs.waterplane_area_m2, L * std::hypot(w, h), 1e-9);
  EXPECT_NEAR(hs.wetted_surface_m2, L * (w + h) + w * h, 1e-9);
}

// Sphere of radius a: fully immersed V = 4/3 pi a^3 with B at the centre; half immersed
// V = 2/3 pi a^3, z_B = -3a/8, A_wp = pi a^2. Faceted sphere: 0.5% at 64 x 128.
TEST(HydrostaticsSphere, VolumeAndCentroidImmersedAndHalfImmersed) {
  const double a = 2;
  const Mesh s = primitives::sphere(a, Vector3d::Zero(), 64, 128);
  const Hydrostatics full = hydrostatics(s, lowered_by(5));
  EXPECT_NEAR(full.volume_m3 / (4.0 / 3 * pi * a * a * a), 1, 5e-3);
  EXPECT_NEAR(full.B_w.z(), -5, 1e-9);
  const Hydrostatics half = hydrostatics(s, Isometry3d::Identity());
  EXPECT_NEAR(half.volume_m3 / (2.0 / 3 * pi * a * a * a), 1, 5e-3);
  EXPECT_NEAR(half.B_w.z() / (-3 * a / 8), 1, 5e-3);
  EXPECT_NEAR(half.waterplane_area_m2 / (pi * a * a), 1, 5e-3);
}

// Horizontal cylinder (radius a, length h) half immersed: V = pi a^2 h / 2,
// z_B = -4a/(3 pi). Vertical cylinder immersed to depth d: V = pi a^2 d, z_B = -d/2.
TEST(HydrostaticsCylinder, HorizontalHalfImmersedAndVerticalVolumes) {
  const double a = 1.5, h = 8;
  const Mesh horiz = primitives::cylinder(a, h, Vector3d::Zero(), 0, 256, 4);
  const Hydrostatics hh = hydrostatics(horiz, Isometry3d::Identity());
  EXPECT_NEAR(hh.volume_m3 / (pi * a * a * h / 2), 1, 5e-4);
  EXPECT_NEAR(hh.B_w.z() / (-4 * a / (3 * pi)), 1, 5e-4);
  const Mesh vert = primitives::cylinder(a, h, Vector3d::Zero(), 2, 256, 4);
  const Hydrostatics hv = hydrostatics(vert, lowered_by(1.0));  // immersed to d = h/2 + 1
  const double d = h / 2 + 1;
  EXPECT_NEAR(hv.volume_m3 / (pi * a * a * d), 1, 5e-4);
  EXPECT_NEAR(hv.B_w.z() / (-d / 2), 1, 5e-4);
}

// Wigley hull y = (B/2)(1-(2x/L)^2)(1-(z/T)^2): V = 4/9 LBT, A_wp = 2/3 LB,
// z_B = -3T/8, BM_T = 3B^2/(35T), BM_L = 3L^2/(40T). The faceted hull converges to them
// at second order in the panel size; the finest mesh is within 0.1%.
TEST(HydrostaticsWigley, ConvergesToClosedFormsAtSecondOrder) {
  const double L = 20, B = 2, T = 1.25;
  struct Exact {
    double V, A, zB, BMT, BML;
  } ex{4.0 / 9 * L * B * T, 2.0 / 3 * L * B, -3 * T / 8, 3 * B * B / (35 * T), 3 * L * L / (40 * T)};
  std::vector<std::array<double, 5>> err;
  for (int n : {10, 20, 40, 80}) {
    const Mesh m = primitives::wigley(L, B, T, 0.5, 2 * n, n / 2);
    const Hydrostatics h = hydrostatics(m, Isometry3d::Identity());
    err.push_back({std::abs(h.volume_m3 / ex.V - 1), std::abs(h.waterplane_area_m2 / ex.A - 1),
                   std::abs(h.B_w.z() / ex.zB - 1), std::abs(h.BM_T_m / ex.BMT - 1),
                   std::abs(h.BM_L_m / ex.BML - 1)});
  }
  for (int q = 0; q < 5; ++q) {
    EXPECT_LT(err.back()[q], 1e-3) << "quantity " << q;
    const double order = std::log2(err[err.size() - 2][q] / err.back()[q]);
    EXPECT_NEAR(order, 2.0, 0.3) << "quantity " << q;
  }
}

// A wetted-surface mesh open at the waterline (WAMIT style): the open edges close the
// waterplane. Hemisphere: V = 2/3 pi a^3, A_wp = pi a^2, BM = I/V = (pi a^4/4)/V = 3a/8.
TEST(HydrostaticsOpenMesh, WaterlineEdgesCloseTheWaterplane) {
  const double a = 1;
  const Mesh hemi = primitives::hemisphere_wetted(a, Vector3d::Zero(), 32, 128);
  const Hydrostatics h = hydrostatics(hemi, Isometry3d::Identity());
  EXPECT_NEAR(h.volume_m3 / (2.0 / 3 * pi), 1, 2e-3);
  EXPECT_NEAR(h.waterplane_area_m2 / pi, 1, 2e-3);
  EXPECT_NEAR(h.BM_T_m / (3 * a / 8), 1, 3e-3);
}

}  // namespace
}  // namespace broach

// Tests of the far-field mean drift force (solver/radiation/mean_drift).
#include "solver/radiation/mean_drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>
#include <vector>

#include "solver/geometry/primitives.hpp"

namespace broach::radiation {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0, g = 9.81;
using cd = std::complex<double>;

/// The wetted part of a closed primitive whose top face lies in z = 0: that face removed.
Mesh without_top_face(const Mesh& closed) {
  Mesh m;
  m.vertices = closed.vertices;
  for (std::size_t t = 0; t < closed.size(); ++t) {
    const auto& tri = closed.triangles[t];
    bool lid = true;
    for (int v : tri) lid = lid && std::abs(closed.vertices[static_cast<std::size_t>(v)].z()) < 1e-12;
    if (!lid) m.add_triangle(tri[0], tri[1], tri[2]);
  }
  return m;
}

/// Havelock (1940), "The pressure of water waves upon a fixed obstacle", Proc. R. Soc. A
/// 175: the mean drift force on a fixed vertical circular cylinder of radius a reaching
/// to infinite depth in deep water, F̄/(ρgA²a), from the near field of MacCamy & Fuchs'
/// diffraction series. On r = a the elevation is ζ(θ) = Σ ε_m (−i)^m c_m cos mθ,
/// c_m = −2i/(π ka H_m⁽²⁾′(ka)) (the Wronskian), the radial velocity vanishes, and the
/// waterline term −¼ρg∮|ζ|²n plus the velocity-squared pressure ¼ρ∬|∇φ|²n (depth factor
/// 1/(2K)) give F̄/(ρgA²a) = (1/8)∮[|ζ_θ|²/(ka)² − |ζ|²] cos θ dθ. The values 0.286,
/// 0.665, 0.600 at ka = 0.5, 1, 1.5 and the long-wave limit (5π²/16)(ka)³ follow.
double havelock_cylinder_drift(double ka) {
  const int n = 2000, terms = 30;
  std::vector<cd> c(terms);
  for (int m = 0; m < terms; ++m) {
    auto jm = [&](int k) { return k < 0 ? -std::cyl_bessel_j(1.0, ka) : std::cyl_bessel_j(k, ka); };
    auto ym = [&](int k) { return k < 0 ? -std::cyl_neumann(1.0, ka) : std::cyl_neumann(k, ka); };
    const cd h2p = 0.5 * cd(jm(m - 1) - jm(m + 1), -(ym(m - 1) - ym(m + 1)));
    c[static_cast<std::size_t>(m)] = cd(0.0, -2.0) / (pi * ka * h2p);
  }
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = 2.0 * pi * i / n;
    cd z = 0.0, zt = 0.0;
    for (int m = 0; m < terms; ++m) {
      const cd w = (m == 0 ? 1.0 : 2.0) * std::pow(cd(0.0, -1.0), m) * c[static_cast<std::size_t>(m)];
      z += w * std::cos(m * th);
      zt -= w * static_cast<double>(m) * std::sin(m * th);
    }
    sum += (std::norm(zt) / (ka * ka) - std::norm(z)) * std::cos(th);
  }
  return sum * (2.0 * pi / n) / 8.0;
}

TEST(HavelockReference, SeriesGivesThePublishedValuesAndTheLongWaveLimit) {
  EXPECT_NEAR(havelock_cylinder_drift(0.5), 0.286, 5e-4);
  EXPECT_NEAR(havelock_cylinder_drift(1.0), 0.665, 5e-4);
  EXPECT_NEAR(havelock_cylinder_drift(1.5), 0.600, 5e-4);
  EXPECT_NEAR(havelock_cylinder_drift(0.05) / (5.0 * pi * pi / 16.0 * std::pow(0.05, 3)), 1.0, 0.01);
}

// A fixed vertical cylinder, a = 1 m, draft 5 m (e^{−2KT} ≤ 7e-3 at ka 0.5: the deep
// part of Havelock's infinite cylinder carries almost no mean flux), 32 facets around, 20
// along. Far-field drift against Havelock (1940). Tolerance 3 %.
TEST(FixedCylinderDrift, FarFieldMatchesHavelock1940) {
  const double a = 1.0, T = 5.0;
  const Mesh m = without_top_face(primitives::cylinder(a, T, {0.0, 0.0, -T / 2}, 2, 32, 20));
  const BemBody body(m, Eigen::Vector3d(0.0, 0.0, -1.0), BemOptions{});
  const double heading[] = {0.0};
  for (double ka : {0.5, 1.0, 1.5}) {
    const FrequencyResult r = body.solve(std::sqrt(ka * g / a), heading, true);
    const MeanDrift d = far_field_mean_drift(body, r, 0);
    const double ref = havelock_cylinder_drift(ka);
    EXPECT_NEAR(d.surge / (rho * g * a), ref, 0.03 * ref) << "ka " << ka;
    // The quads are split along one diagonal, so the mesh is not quite mirror-symmetric.
    EXPECT_NEAR(d.sway / (rho * g * a), 0.0, 0.005 * ref) << "ka " << ka;
    std::printf("%zu panels, ka %.1f: F/(rho g A^2 a) %.4f (Havelock %.4f), residual %.2e\n",
                body.panel_count(), ka,
                d.surge / (rho * g * a), ref, d.energy_residual);
    EXPECT_LT(std::abs(d.energy_residual), 0.02) << "ka " << ka;
  }
}

// A floating hemisphere, a = 1 m, G 0.2 m below the waterplane, free in surge, heave and
// pitch: its only damping is wave radiation, so the energy the scattered and radiated
// waves carry away equals what the interference with the incident wave removes (the
// optical theorem, mean_drift.hpp); and a free body in long waves moves with the wave and
// feels almost no drift, where the same body held fixed does. Tolerances: residual 2 %
// (where the free body's flux is not itself near zero), free drift at Ka 0.3 under 2 % of
// the held one. Measured: residuals ≤ 2.5e-4; Ka 0.3 free 6e-7 against held 0.043 ρga.
TEST(FloatingHemisphereDrift, OpticalTheoremHoldsAndLongWavesDriftLessThanHeld) {
  const double a = 1.0, zG = -0.2, V = 2.0 / 3.0 * pi * a * a * a;
  const BemBody body(primitives::hemisphere_wetted(a, Eigen::Vector3d::Zero(), 8, 28),
                     Eigen::Vector3d(0.0, 0.0, zG), BemOptions{});
  Matrix6d M = Matrix6d::Zero(), C = Matrix6d::Zero();
  const double m = rho * V, k2 = 0.4 * a * a;  // radius of gyration² about G (assumed)
  M.diagonal() << m, m, m, m * k2, m * k2, m * k2;
  const double zB = -3.0 * a / 8.0, Iwp = pi * std::pow(a, 4) / 4.0;
  C(2, 2) = rho * g * pi * a * a;
  C(3, 3) = C(4, 4) = rho * g * (Iwp + V * (zB - zG));
  const double heading[] = {0.0};
  for (double ka : {0.3, 0.8, 1.5}) {
    const FrequencyResult r = body.solve(std::sqrt(ka * g / a), heading, true);
    const Vector6cd xi = floating_response(r, 0, M, C);
    const MeanDrift free = far_field_mean_drift(body, r, 0, xi);
    const MeanDrift held = far_field_mean_drift(body, r, 0);
    std::printf("Ka %.1f: free %.2e held %.4f (rho g a), residuals %.1e %.1e\n", ka,
                free.surge / (rho * g * a), held.surge / (rho * g * a), free.energy_residual,
                held.energy_residual);
    EXPECT_LT(std::abs(held.energy_residual), 0.02) << "Ka " << ka;
    if (ka < 0.5) {  // the free body barely scatters: its drift and flux nearly vanish
      EXPECT_LT(std::abs(free.surge), 0.02 * held.surge) << "Ka " << ka;
    } else {
      EXPECT_LT(std::abs(free.energy_residual), 0.02) << "Ka " << ka;
      EXPECT_GT(free.surge, 0.0) << "Ka " << ka;
    }
  }
}

TEST(MeanDriftInput, RefusesAResultWithoutSourceStrengths) {
  const BemBody body(primitives::hemisphere_wetted(1.0, Eigen::Vector3d::Zero(), 4, 12),
                     Eigen::Vector3d::Zero(), BemOptions{});
  const double heading[] = {0.0};
  const FrequencyResult r = body.solve(2.0, heading);
  EXPECT_THROW(far_field_mean_drift(body, r, 0), std::invalid_argument);
  const FrequencyResult kept = body.solve(2.0, heading, true);
  EXPECT_THROW(far_field_mean_drift(body, kept, 1), std::invalid_argument);
  EXPECT_THROW(far_field_mean_drift(body, kept, 0, Vector6cd::Zero(), 8), std::invalid_argument);
}

}  // namespace
}  // namespace broach::radiation

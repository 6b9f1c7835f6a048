#include "solver/forces/crossflow_drag.hpp"

#include <cmath>

#include "solver/core/json_reader.hpp"

namespace broach {

CrossflowDragConfig parse_crossflow_drag_config(JsonReader& r) {
  CrossflowDragConfig c;
  if (!r.ok()) return c;
  c.cd = r.number_or("cd", c.cd, {.min = 0, .max = 3});
  r.reject_unknown();
  return c;
}

CrossflowDrag::CrossflowDrag(const CrossflowDragConfig& cfg, const CraftGeometry& g,
                             const Environment& env)
    : cfg_(cfg), rho_(env.rho_kg_m3), z_wl_(g.zG_above_water_m) {
  for (std::size_t i = 0; i + 1 < g.stations.size(); ++i) {
    const auto& a = g.stations[i];
    const auto& b = g.stations[i + 1];
    if (b.x_b_m <= a.x_b_m) continue;  // stations are aft to forward; skip repeats
    if (a.draft_m <= 0 && b.draft_m <= 0) continue;
    strips_.push_back({a.x_b_m, b.x_b_m, std::max(0.0, a.draft_m), std::max(0.0, b.draft_m)});
  }
}

Eigen::Vector3d CrossflowDrag::integrate(double v, double r) const {
  // Three-point Gauss-Legendre on [-1, 1]: exact to degree 5.
  static constexpr double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double Iy = 0, Ik = 0, In = 0;
  auto piece = [&](const Strip& s, double xa, double xb) {
    if (xb <= xa) return;
    const double h = 0.5 * (xb - xa), m = 0.5 * (xa + xb);
    for (int k = 0; k < 3; ++k) {
      const double x = m + h * gx[k];
      const double t = (x - s.x0) / (s.x1 - s.x0);
      const double T = s.T0 + t * (s.T1 - s.T0);
      const double w = v + x * r;
      const double f = T * std::abs(w) * w * gw[k] * h;
      Iy += f;
      In += x * f;
      Ik += (z_wl_ + 0.5 * T) * f;
    }
  };
  for (const auto& s : strips_) {
    // Split where the local cross flow v + x r changes sign (|w| w is not polynomial there).
    double x0 = s.x0, x1 = s.x1;
    if (r != 0) {
      const double xz = -v / r;
      if (xz > x0 && xz < x1) {
        piece(s, x0, xz);
        piece(s, xz, x1);
        continue;
      }
    }
    piece(s, x0, x1);
  }
  const double q = 0.5 * rho_ * cfg_.cd;
  return {-q * Iy, q * Ik, -q * In};
}

Wrench CrossflowDrag::evaluate(const ForceInput& in, ForceWorkspace*) const {
  const Eigen::Vector3d ykn = integrate(in.state->velocity_b.y(), in.state->omega_b.z());
  Wrench w;
  w.force_b.y() = ykn.x();
  w.moment_b.x() = ykn.y();
  w.moment_b.z() = ykn.z();
  return w;
}

}  // namespace broach

#include "solver/geometry/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "solver/geometry/wetted_surface.hpp"

namespace broach {
namespace {
using Eigen::Vector3d;

// Average of a quadratic function over a triangle: the edge-midpoint rule is exact.
template <class F>
double quadratic_mean(const Vector3d& a, const Vector3d& b, const Vector3d& c, F&& f) {
  return (f(0.5 * (a + b)) + f(0.5 * (b + c)) + f(0.5 * (c + a))) / 3.0;
}

// Edges used by exactly one triangle, in that triangle's sense (open meshes only).
std::vector<std::array<int, 2>> boundary_edges(const Mesh& m) {
  std::map<std::pair<int, int>, int> count;  // undirected edge -> uses
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::array<int, 2>> out;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if (count[{std::min(a, b), std::max(a, b)}] == 1) out.push_back({a, b});
    }
  return out;
}

class Accumulator {
 public:
  void triangle(const Vector3d& a, const Vector3d& b, const Vector3d& c, bool wetted) {
    const Vector3d N2 = (b - a).cross(c - a);  // twice the area times the unit normal
    const double nz_area = 0.5 * N2.z();
    vol_ += nz_area * (a.z() + b.z() + c.z()) / 3.0;
    mx_ += nz_area * quadratic_mean(a, b, c, [](const Vector3d& p) { return p.x() * p.z(); });
    my_ += nz_area * quadratic_mean(a, b, c, [](const Vector3d& p) { return p.y() * p.z(); });
    mz_ += nz_area * quadratic_mean(a, b, c, [](const Vector3d& p) { return 0.5 * p.z() * p.z(); });
    if (wetted) area_ += 0.5 * N2.norm();
  }
  // Green's theorem over the waterline; segments run clockwise seen from above.
  void segment(const Vector3d& p, const Vector3d& q) {
    const double cr = p.x() * q.y() - q.x() * p.y();
    wa_ -= cr / 2;
    sx_ -= (p.x() + q.x()) * cr / 6;
    sy_ -= (p.y() + q.y()) * cr / 6;
    ixx_ -= (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cr / 12;
    iyy_ -= (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cr / 12;
  }
  Hydrostatics result(const Eigen::Isometry3d& X_wh) const {
    Hydrostatics h;
    h.volume_m3 = vol_;
    h.wetted_surface_m2 = area_;
    if (vol_ > 0) h.B_w = Vector3d(mx_ / vol_, my_ / vol_, mz_ / vol_);
    h.B_h = X_wh.inverse() * h.B_w;
    h.waterplane_area_m2 = wa_;
    if (wa_ > 0) {
      h.waterplane_centroid_w = Eigen::Vector2d(sx_ / wa_, sy_ / wa_);
      h.I_T_m4 = ixx_ - wa_ * h.waterplane_centroid_w.y() * h.waterplane_centroid_w.y();
      h.I_L_m4 = iyy_ - wa_ * h.waterplane_centroid_w.x() * h.waterplane_centroid_w.x();
    }
    if (vol_ > 0) {
      h.BM_T_m = h.I_T_m4 / vol_;
      h.BM_L_m = h.I_L_m4 / vol_;
    }
    return h;
  }

 private:
  double vol_ = 0, mx_ = 0, my_ = 0, mz_ = 0, area_ = 0;
  double wa_ = 0, sx_ = 0, sy_ = 0, ixx_ = 0, iyy_ = 0;
};

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
}  // namespace

Eigen::Isometry3d FloatingPose::X_wh() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rot_y(-trim_rad) * rot_x(heel_rad);
  X.translation() = Vector3d(0, 0, zG_w_m) - X.linear() * G_h;
  return X;
}

HydrostaticsEvaluator::HydrostaticsEvaluator(const Mesh& mesh_h)
    : mesh_(&mesh_h), open_edges_(boundary_edges(mesh_h)) {
  p_.resize(mesh_h.vertices.size());
  s_.resize(mesh_h.vertices.size());
  const double extent = [&] {
    Eigen::AlignedBox3d box;
    for (const auto& v : mesh_h.vertices) box.extend(v);
    return box.isEmpty() ? 1.0 : box.diagonal().norm();
  }();
  plane_tol_ = 1e-9 * extent;
}

Hydrostatics HydrostaticsEvaluator::evaluate(const Eigen::Isometry3d& X_wh) {
  const Mesh& m = *mesh_;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    p_[i] = X_wh * m.vertices[i];
    // A vertex within round-off of the plane lies on it (wet): otherwise a mesh open at
    // the waterline would get a sliver cut as well as its own boundary edge.
    s_[i] = std::abs(p_[i].z()) <= plane_tol_ ? 0.0 : p_[i].z();
  }
  Accumulator acc;
  clip_wetted(
      m, p_, s_, LinearLevel{},
      [&](std::size_t k, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
        acc.triangle(a, b, c, !m.is_internal(k));
      },
      [&](std::size_t, const Vector3d& p, const Vector3d& q) { acc.segment(p, q); });
  // An open mesh (wetted surface only) is closed by its boundary edges in the plane.
  for (const auto& e : open_edges_)
    if (std::abs(s_[e[0]]) <= plane_tol_ && std::abs(s_[e[1]]) <= plane_tol_)
      acc.segment(p_[e[0]], p_[e[1]]);
  return acc.result(X_wh);
}

Hydrostatics hydrostatics(const Mesh& mesh_h, const Eigen::Isometry3d& X_wh) {
  HydrostaticsEvaluator ev(mesh_h);
  return ev.evaluate(X_wh);
}

namespace {
struct Residual {
  Hydrostatics hs;
  Eigen::Vector2d r;  // (volume error / target volume, x_B_w / length scale)
};
}  // namespace

Equilibrium float_at_rest(const Mesh& mesh_h, double mass_kg, const Vector3d& G_h, double rho,
                          double heel_rad, bool free_trim) {
  if (!(mass_kg > 0) || !(rho > 0)) throw std::invalid_argument("float_at_rest: mass and density must be positive");
  HydrostaticsEvaluator ev(mesh_h);
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh_h.vertices) box.extend(v);
  const double Lscale = std::max(box.sizes().x(), 1e-6);
  const double V0 = mass_kg / rho;
  FloatingPose pose;
  pose.G_h = G_h;
  pose.heel_rad = heel_rad;
  auto eval = [&](const FloatingPose& ps) {
    Residual res;
    res.hs = ev.evaluate(ps.X_wh());
    res.r = Eigen::Vector2d(res.hs.volume_m3 / V0 - 1.0, free_trim ? res.hs.B_w.x() / Lscale : 0.0);
    return res;
  };
  // Bracket and bisect the height of G for the volume (monotone in zG), trim zero.
  const double R = box.diagonal().norm();
  double lo = -R - std::abs(G_h.z()), hi = R + std::abs(G_h.z());  // fully immersed .. fully dry
  pose.zG_w_m = lo;
  const double V_max = eval(pose).hs.volume_m3;
  if (!(V_max > V0))
    throw std::runtime_error("float_at_rest: the mesh cannot displace the mass (fully immersed volume " +
                             std::to_string(V_max) + " m3 < " + std::to_string(V0) + " m3 needed)");
  for (int it = 0; it < 60; ++it) {
    pose.zG_w_m = 0.5 * (lo + hi);
    (eval(pose).hs.volume_m3 > V0 ? lo : hi) = pose.zG_w_m;
  }
  // Newton on (zG, trim) with a finite-difference Jacobian.
  Equilibrium eq;
  Residual res = eval(pose);
  for (int it = 0; it < 50; ++it) {
    eq.iterations = it;
    if (res.r.cwiseAbs().maxCoeff() < 1e-11) break;
    Eigen::Matrix2d J;
    const double hz = 1e-6 * Lscale, ht = 1e-6;
    FloatingPose pz = pose;
    pz.zG_w_m += hz;
    J.col(0) = (eval(pz).r - res.r) / hz;
    if (free_trim) {
      FloatingPose pt = pose;
      pt.trim_rad += ht;
      J.col(1) = (eval(pt).r - res.r) / ht;
    } else {
      J.col(1) = Eigen::Vector2d(0, 1);
    }
    Eigen::Vector2d step = -J.fullPivLu().solve(res.r);
    // Damped: never more than a tenth of the length in height, 5 degrees in trim.
    const double scale = std::min({1.0, 0.1 * Lscale / std::max(std::abs(step(0)), 1e-300),
                                   0.087 / std::max(std::abs(step(1)), 1e-300)});
    double lambda = scale;
    for (int ls = 0; ls < 20; ++ls) {
      FloatingPose trial = pose;
      trial.zG_w_m += lambda * step(0);
      trial.trim_rad += lambda * step(1);
      Residual rt = eval(trial);
      if (rt.r.norm() < res.r.norm() || ls == 19) {
        pose = trial;
        res = rt;
        break;
      }
      lambda *= 0.5;
    }
  }
  if (res.r.cwiseAbs().maxCoeff() > 1e-8)
    throw std::runtime_error("float_at_rest: no equilibrium found (residual " +
                             std::to_string(res.r.norm()) + ")");
  eq.pose = pose;
  eq.hs = res.hs;
  const double zG = pose.zG_w_m;
  eq.GM_T_m = res.hs.B_w.z() + res.hs.BM_T_m - zG;
  eq.GM_L_m = res.hs.B_w.z() + res.hs.BM_L_m - zG;
  return eq;
}

std::vector<GZPoint> gz_curve(const Mesh& mesh_h, double mass_kg, const Vector3d& G_h, double rho,
                              const std::vector<double>& heels_rad) {
  std::vector<GZPoint> out;
  out.reserve(heels_rad.size());
  for (double phi : heels_rad) {
    const Equilibrium eq = float_at_rest(mesh_h, mass_kg, G_h, rho, phi, true);
    // G lies at (0, 0, zG) in the water frame; the righting lever is the horizontal
    // distance from G to the vertical through B, positive when it rights the craft.
    out.push_back({phi, -eq.hs.B_w.y(), eq.pose.trim_rad, eq.pose.zG_w_m});
  }
  return out;
}

double gz_area_m_rad(const std::vector<GZPoint>& gz, double to_rad) {
  double a = 0;
  for (std::size_t i = 1; i < gz.size(); ++i)
    if (gz[i].heel_rad <= to_rad + 1e-12) a += 0.5 * (gz[i].GZ_m + gz[i - 1].GZ_m) * (gz[i].heel_rad - gz[i - 1].heel_rad);
  return a;
}

GZPoint gz_maximum(const std::vector<GZPoint>& gz) {
  GZPoint best = gz.front();
  for (const GZPoint& p : gz)
    if (p.GZ_m > best.GZ_m) best = p;
  return best;
}

double tonnes_per_cm(double rho_kg_m3, double waterplane_area_m2) {
  return rho_kg_m3 * waterplane_area_m2 / 1000.0 / 100.0;
}

double moment_to_change_trim_1cm_t_m(double rho_kg_m3, double volume_m3, double GM_L_m, double Lpp_m) {
  return rho_kg_m3 * volume_m3 / 1000.0 * GM_L_m / (100.0 * Lpp_m);
}

}  // namespace broach

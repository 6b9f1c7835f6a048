#include "solver/geometry/appendages.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/core/text.hpp"

namespace broach {
namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;


// Appends the y-mirror of `m` (triangles reversed so it stays outward).
Mesh mirrored(const Mesh& m) {
  Mesh out = m;
  for (auto& v : out.vertices) v.y() = -v.y();
  for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

// Stations nearest to an x position.
int nearest_station(const LoftedHull& h, double x) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(h.sections.size()); ++i)
    if (std::abs(h.sections[i].x_m - x) < std::abs(h.sections[best].x_m - x)) best = i;
  return best;
}

// The tube's section at station i (port): arc points from the sheer Q1 over the outside
// to the band bottom Q0, in the (y, z) plane. Centre C = M + d n, d = sqrt(R^2 - c^2/4),
// n the outward normal of the chord; point(phi) = C + R (cos phi n + sin phi t), from
// phi_1 = atan2(c/2, -d) down to -phi_1. The end points are the hull's own.
std::vector<Eigen::Vector2d> tube_arc(const Section& s, double diameter, int arc_panels) {
  const Eigen::Vector2d q0 = s.yz[s.yz.size() - 2];
  const Eigen::Vector2d q1 = s.yz.back();
  const double c = (q1 - q0).norm();
  const double R = 0.5 * diameter;
  const Eigen::Vector2d t = (q1 - q0) / c;
  const Eigen::Vector2d n(t.y(), -t.x());
  const double d = std::sqrt(std::max(0.0, R * R - 0.25 * c * c));
  const Eigen::Vector2d C = 0.5 * (q0 + q1) + d * n;
  const double phi1 = std::atan2(0.5 * c, -d);
  std::vector<Eigen::Vector2d> arc;
  arc.push_back(q1);
  for (int k = 1; k < arc_panels; ++k) {
    const double phi = phi1 * (1.0 - 2.0 * k / arc_panels);
    arc.push_back(C + R * (std::cos(phi) * n + std::sin(phi) * t));
  }
  arc.push_back(q0);
  return arc;
}

}  // namespace

MassItem solid_properties(const Mesh& shell, double mass_kg, std::string name) {
  double V = 0;
  Vector3d first = Vector3d::Zero();
  Matrix3d second = Matrix3d::Zero();  // int x x^T dV about the origin
  // Shift to a point near the shell for round-off.
  const Vector3d o = shell.vertices.empty() ? Vector3d::Zero() : shell.vertices.front();
  for (const auto& t : shell.triangles) {
    const Vector3d a = shell.vertices[t[0]] - o, b = shell.vertices[t[1]] - o,
                   c = shell.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vector3d s = a + b + c;
    V += v;
    first += v * s / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassItem m;
  m.name = std::move(name);
  m.mass_kg = mass_kg;
  m.volume_m3 = V;
  if (V <= 0) return m;
  const Vector3d g = first / V;
  m.centroid_h = g + o;
  const Matrix3d C = (second - V * g * g.transpose()) * (mass_kg / V);
  m.inertia_centroid_h = C.trace() * Matrix3d::Identity() - C;
  return m;
}

void validate(const SkegParameters& s, const HullForm& form, const std::string& path,
              InputIssues& issues) {
  auto need = [&](bool ok, const std::string& key, const std::string& what) {
    if (!ok) issues.add(path + "/" + key, what);
  };
  const double x_end = form.planar_bottom_end_x_m();
  need(s.thickness_m > 0 && s.thickness_m < 0.5, "thickness_m", "must lie in (0, 0.5)");
  need(s.span_m > 0, "span_m", "must be > 0");
  need(s.root_chord_m > 0, "root_chord_m", "must be > 0");
  need(s.tip_chord_m > 0 && s.tip_chord_m <= s.root_chord_m, "tip_chord_m",
       "must lie in (0, root_chord_m]");
  need(s.mass_each_kg >= 0, "mass_each_kg", "must be >= 0");
  need(s.trailing_edge_x_m >= 0, "trailing_edge_x_m", "must be >= 0 (forward of the transom)");
  need(s.trailing_edge_x_m + s.root_chord_m <= x_end + 1e-9, "root_chord_m",
       "the root must end within the planar bottom, x_h <= " + short_text(x_end) +
           " m (straight keel, constant deadrise): got leading edge at " +
           short_text(s.trailing_edge_x_m + s.root_chord_m) + " m");
  if (!issues.empty()) return;
  for (int i = 0; i <= 20; ++i) {
    const double x = s.trailing_edge_x_m + s.root_chord_m * i / 20.0;
    if (s.lateral_offset_m - 0.5 * s.thickness_m <= 0 ||
        s.lateral_offset_m + 0.5 * s.thickness_m >= form.chine_y(x)) {
      issues.add(path + "/lateral_offset_m",
                 "the skeg root must lie on the bottom, between the keel and the chine (half-breadth " +
                     short_text(form.chine_y(x)) + " m at x_h = " + short_text(x) + " m)");
      return;
    }
  }
}

void validate(const TubeParameters& t, const HullForm& form, const std::string& path,
              InputIssues& issues) {
  const auto& p = form.parameters();
  if (!(t.diameter_m > p.gunwale_band_m))
    issues.add(path + "/diameter_m", "must exceed /hull/gunwale_band_m (" + short_text(p.gunwale_band_m) +
                                         " m), the chord of the tube's contact face");
  // Named by the case's own keys (aft_end_from_AP_m, fwd_end_from_AP_m).
  if (!(t.aft_end_x_m >= 0)) issues.add(path + "/aft_end_from_AP_m", "must be >= 0");
  if (!(t.fwd_end_x_m > t.aft_end_x_m && t.fwd_end_x_m < 0.95 * p.Lpp_m))
    issues.add(path + "/fwd_end_from_AP_m", "must lie in (aft_end_from_AP_m, 0.95 Lpp) = (" + short_text(t.aft_end_x_m) +
                                                ", " + short_text(0.95 * p.Lpp_m) + ") m: the tube ends before the stem, got " +
                                                short_text(t.fwd_end_x_m) + " m");
  if (!(t.mass_per_length_kg_m >= 0)) issues.add(path + "/mass_per_length_kg_m", "must be >= 0");
}

MassItem add_skegs(LoftedHull& hull, const HullForm& form, const SkegParameters& s,
                   double panel_length_m) {
  const int nc = std::max(2, static_cast<int>(std::lround(s.root_chord_m / panel_length_m)));
  const int nv = std::max(1, static_cast<int>(std::lround(s.span_m / panel_length_m)));
  Mesh k;
  // V[w][u][v]: w = 0 the inner face (y = offset - t/2), 1 the outer face.
  std::vector<std::vector<std::vector<int>>> V(2, std::vector<std::vector<int>>(nc + 1, std::vector<int>(nv + 1)));
  for (int w = 0; w < 2; ++w) {
    const double y = s.lateral_offset_m + (w == 0 ? -0.5 : 0.5) * s.thickness_m;
    for (int u = 0; u <= nc; ++u)
      for (int v = 0; v <= nv; ++v) {
        const double fv = static_cast<double>(v) / nv;
        const double chord = s.root_chord_m + (s.tip_chord_m - s.root_chord_m) * fv;
        const double x = s.trailing_edge_x_m + chord * u / nc;
        V[w][u][v] = k.add_vertex(Vector3d(x, y, form.bottom_z(x, y) - fv * s.span_m));
      }
  }
  auto quad = [&](int a, int b, int c, int d, bool flip, bool internal) {
    if (!flip) {
      k.add_triangle(a, b, c, Component::skeg, internal);
      k.add_triangle(a, c, d, Component::skeg, internal);
    } else {
      k.add_triangle(a, c, b, Component::skeg, internal);
      k.add_triangle(a, d, c, Component::skeg, internal);
    }
  };
  for (int u = 0; u < nc; ++u)
    for (int v = 0; v < nv; ++v) {
      // Outer face, normal +y = e_u x e_v (e_u forward, e_v down); inner face reversed.
      quad(V[1][u][v], V[1][u + 1][v], V[1][u + 1][v + 1], V[1][u][v + 1], false, false);
      quad(V[0][u][v], V[0][u + 1][v], V[0][u + 1][v + 1], V[0][u][v + 1], true, false);
    }
  for (int u = 0; u < nc; ++u) {
    // Root (normal +z = e_u x e_w, into the hull): internal. Tip reversed.
    quad(V[0][u][0], V[0][u + 1][0], V[1][u + 1][0], V[1][u][0], false, true);
    quad(V[0][u][nv], V[0][u + 1][nv], V[1][u + 1][nv], V[1][u][nv], true, false);
  }
  for (int v = 0; v < nv; ++v) {
    // Trailing edge (normal -x), leading edge (+x): e_v x e_w = +x.
    quad(V[0][0][v], V[0][0][v + 1], V[1][0][v + 1], V[1][0][v], true, false);
    quad(V[0][nc][v], V[0][nc][v + 1], V[1][nc][v + 1], V[1][nc][v], false, false);
  }
  Mesh pair = k;
  pair.append(mirrored(k));
  MassItem item = solid_properties(pair, 2 * s.mass_each_kg, "skegs");
  hull.mesh.append(pair);
  return item;
}

double tube_max_half_breadth(const LoftedHull& hull, const TubeParameters& t) {
  const int i0 = nearest_station(hull, t.aft_end_x_m);
  const int i1 = nearest_station(hull, t.fwd_end_x_m);
  double ymax = 0;
  for (int i = i0; i <= i1; ++i)
    for (const auto& q : tube_arc(hull.sections[i], t.diameter_m, 64)) ymax = std::max(ymax, q.x());
  return ymax;
}

MassItem add_tube(LoftedHull& hull, const TubeParameters& t, int arc_panels) {
  arc_panels = std::max(arc_panels, 3);
  const int i0 = nearest_station(hull, t.aft_end_x_m);
  const int i1 = std::max(i0 + 1, nearest_station(hull, t.fwd_end_x_m));
  const int np = static_cast<int>(hull.sections.front().yz.size());
  Mesh m;
  std::vector<std::vector<int>> A;  // A[i - i0][k]
  double length = 0;
  for (int i = i0; i <= i1; ++i) {
    const auto& s = hull.sections[i];
    std::vector<int> row;
    for (const auto& q : tube_arc(s, t.diameter_m, arc_panels))
      row.push_back(m.add_vertex(Vector3d(s.x_m, q.x(), q.y())));
    A.push_back(row);
    if (i > i0) length += (m.vertices[A.back()[0]] - m.vertices[A[A.size() - 2][0]]).norm();
  }
  const int n = arc_panels;
  for (int r = 0; r + 1 < static_cast<int>(A.size()); ++r) {
    // Outer surface: normal e_x x e_k (e_k runs from the sheer over the outside).
    for (int k = 0; k < n; ++k) {
      const int a = A[r][k], b = A[r + 1][k], c = A[r + 1][k + 1], d = A[r][k + 1];
      m.add_triangle(a, b, c, Component::tube);
      m.add_triangle(a, c, d, Component::tube);
    }
    // Contact face: the hull's gunwale-band triangles (a', d', c'), (a', c', b') of
    // quad a' = Q0_i, b' = Q0_i+1, c' = Q1_i+1, d' = Q1_i, reversed.
    m.add_triangle(A[r][n], A[r + 1][0], A[r][0], Component::tube, true);
    m.add_triangle(A[r][n], A[r + 1][n], A[r + 1][0], Component::tube, true);
  }
  // End caps: fans from the sheer point; aft cap outward -x, forward cap +x.
  for (int k = 1; k < n; ++k) {
    m.add_triangle(A.front()[0], A.front()[k], A.front()[k + 1], Component::tube);
    m.add_triangle(A.back()[0], A.back()[k + 1], A.back()[k], Component::tube);
  }
  Mesh pair = m;
  pair.append(mirrored(m));
  MassItem item = solid_properties(pair, 2 * length * t.mass_per_length_kg_m, "tube");

  // The hull's gunwale band under the tube lies against it: internal.
  auto& in = hull.mesh.internal;
  if (in.empty()) in.assign(hull.mesh.size(), false);
  for (int side = 0; side < 2; ++side)
    for (int i = i0; i < i1; ++i)
      for (int tri : hull.quad_triangles[side][i][np - 2])
        if (tri >= 0) in[tri] = true;
  hull.mesh.append(pair);
  return item;
}

}  // namespace broach

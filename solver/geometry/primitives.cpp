#include "solver/geometry/primitives.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace broach::primitives {
namespace {
using Eigen::Vector3d;

// A structured grid of (nu+1) x (nv+1) vertices from a parametric map, two triangles
// per cell, oriented so that (d/du x d/dv) is the outward direction.
template <class F>
void add_grid(Mesh& m, int nu, int nv, F&& map, bool flip) {
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) m.add_vertex(map(double(i) / nu, double(j) / nv));
  auto id = [&](int i, int j) { return base + i * (nv + 1) + j; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (flip) std::swap(b, d);
      m.add_triangle(a, b, c);
      m.add_triangle(a, c, d);
    }
}

// Merges coincident vertices (exact match after the grid maps), so that shells are
// closed with shared edges.
Mesh weld(const Mesh& in, double tol) {
  Mesh out;
  std::vector<int> map(in.vertices.size());
  for (std::size_t i = 0; i < in.vertices.size(); ++i) {
    int found = -1;
    for (std::size_t k = 0; k < out.vertices.size(); ++k)
      if ((out.vertices[k] - in.vertices[i]).squaredNorm() <= tol * tol) {
        found = static_cast<int>(k);
        break;
      }
    map[i] = found >= 0 ? found : out.add_vertex(in.vertices[i]);
  }
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const auto& tr = in.triangles[t];
    const int a = map[tr[0]], b = map[tr[1]], c = map[tr[2]];
    if (a == b || b == c || c == a) continue;  // collapsed at a pole
    out.add_triangle(a, b, c, in.components[t]);
  }
  return out;
}
}  // namespace

Mesh box(double L, double B, double D, double x0, double z0, int nx, int ny, int nz) {
  Mesh m;
  const Vector3d o(x0, -B / 2, z0);
  const Vector3d ex(L, 0, 0), ey(0, B, 0), ez(0, 0, D);
  // Each face: origin, two edge vectors (u x v outward), counts.
  auto face = [&](Vector3d org, Vector3d u, Vector3d v, int nu, int nv) {
    add_grid(m, nu, nv, [&](double a, double b) { return Vector3d(org + a * u + b * v); }, false);
  };
  face(o, ey, ex, ny, nx);              // bottom z = z0, normal -z
  face(o + ez, ex, ey, nx, ny);         // top, normal +z
  face(o, ex, ez, nx, nz);              // y = -B/2 (starboard), normal -y
  face(o + ey, ez, ex, nz, nx);         // y = +B/2, normal +y
  face(o, ez, ey, nz, ny);              // x = x0, normal -x
  face(o + ex, ey, ez, ny, nz);         // x = x0 + L, normal +x
  return weld(m, 1e-9 * (L + B + D));
}

Mesh ellipsoid(double ax, double ay, double az, const Vector3d& c, int n_theta, int n_phi) {
  Mesh m;
  const double pi = std::numbers::pi;
  // u: polar angle 0..pi from +z, v: azimuth 0..2pi. d/du x d/dv points outward.
  add_grid(m, n_theta, n_phi, [&](double u, double v) {
    const double th = pi * u, ph = 2 * pi * v;
    return Vector3d(c + Vector3d(ax * std::sin(th) * std::cos(ph), ay * std::sin(th) * std::sin(ph),
                                 az * std::cos(th)));
  }, false);
  return weld(m, 1e-9 * (ax + ay + az));
}

Mesh sphere(double a, const Vector3d& c, int n_theta, int n_phi) {
  return ellipsoid(a, a, a, c, n_theta, n_phi);
}

Mesh cylinder(double a, double h, const Vector3d& c, int axis, int n_around, int n_along) {
  Mesh m;
  const double pi = std::numbers::pi;
  // Built along z, then rotated so that z maps to the requested axis.
  auto place = [&](Vector3d p) -> Vector3d {
    if (axis == 0) return c + Vector3d(p.z(), p.x(), p.y());
    if (axis == 1) return c + Vector3d(p.y(), p.z(), p.x());
    return c + p;
  };
  add_grid(m, n_along, n_around, [&](double u, double v) {
    const double ph = 2 * pi * v;
    return place(Vector3d(a * std::cos(ph), a * std::sin(ph), -h / 2 + h * u));
  }, true);  // (d/dz x d/dphi) points inward: flipped
  const int nr = std::max(1, n_around / 8);
  // End caps as polar grids (outward: -z at the bottom, +z at the top).
  add_grid(m, nr, n_around, [&](double u, double v) {
    const double ph = 2 * pi * v;
    return place(Vector3d(a * u * std::cos(ph), a * u * std::sin(ph), -h / 2));
  }, true);
  add_grid(m, nr, n_around, [&](double u, double v) {
    const double ph = 2 * pi * v;
    return place(Vector3d(a * u * std::cos(ph), a * u * std::sin(ph), h / 2));
  }, false);
  return weld(m, 1e-9 * (a + h));
}

Mesh wigley(double L, double B, double T, double deck_z, int n_along, int n_depth) {
  Mesh m;
  auto half = [&](double x, double z) {
    const double zz = std::min(z, 0.0);  // wall-sided above the waterline
    return (B / 2) * (1 - std::pow(2 * x / L, 2)) * (1 - std::pow(zz / T, 2));
  };
  // z from -T (keel) to deck_z: the waterline z = 0 is a grid line when deck_z > 0.
  const int n_above = deck_z > 0 ? std::max(1, n_depth / 4) : 0;
  auto zof = [&](double v) {
    const double k = v * (n_depth + n_above);
    return k <= n_depth ? -T + T * k / n_depth : deck_z * (k - n_depth) / n_above;
  };
  const int nv = n_depth + n_above;
  // Port side (y > 0): u along x, v up: d/du x d/dv = (+x) x (+z) = -y ... so flip.
  add_grid(m, n_along, nv, [&](double u, double v) {
    const double x = -L / 2 + L * u, z = zof(v);
    return Vector3d(x, half(x, z), z);
  }, true);
  add_grid(m, n_along, nv, [&](double u, double v) {
    const double x = -L / 2 + L * u, z = zof(v);
    return Vector3d(x, -half(x, z), z);
  }, false);
  // Deck: between the two sides at z = deck_z, normal +z.
  const int ny = std::max(2, n_depth / 2);
  add_grid(m, n_along, ny, [&](double u, double v) {
    const double x = -L / 2 + L * u, w = half(x, deck_z);
    return Vector3d(x, -w + 2 * w * v, deck_z);
  }, false);
  // The keel line y = 0 at z = -T is shared by both sides; the ends x = ±L/2 have zero
  // breadth, so the sides meet along the stem and stern lines.
  return weld(m, 1e-9 * (L + B + T));
}

Mesh journee_wigley_wetted(double L, double B, double T, double alpha, int n_along, int n_depth) {
  Mesh m;
  auto half = [&](double x, double z) {
    const double xi2 = std::pow(2 * x / L, 2), ze2 = std::pow(z / T, 2);
    const double eta = (1 - ze2) * (1 - xi2) * (1 + 0.2 * xi2) +
                       alpha * ze2 * (1 - std::pow(ze2, 4)) * std::pow(1 - xi2, 4);
    return (B / 2) * std::max(eta, 0.0);
  };
  // Vertices (i, j) at x = -L/2 + L i/n_along, z = -T + T j/n_depth, port then starboard.
  // Each cell is split along a diagonal, the same on both sides (so the mesh mirrors
  // triangle for triangle); the diagonal avoids a triangle whose three vertices lie on
  // the zero-breadth keel and stem/stern lines (a panel in the centre plane).
  auto id = [&](int side, int i, int j) {
    return side * (n_along + 1) * (n_depth + 1) + i * (n_depth + 1) + j;
  };
  for (const double side : {1.0, -1.0})
    for (int i = 0; i <= n_along; ++i)
      for (int j = 0; j <= n_depth; ++j) {
        const double x = -L / 2 + L * i / n_along, z = -T + T * j / n_depth;
        m.add_vertex(Vector3d(x, side * half(x, z), z));
      }
  auto on_centre = [&](int v) { return m.vertices[v].y() == 0.0; };
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < n_along; ++i)
      for (int j = 0; j < n_depth; ++j) {
        int a = id(s, i, j), b = id(s, i + 1, j), c = id(s, i + 1, j + 1), d = id(s, i, j + 1);
        const bool ac = !(on_centre(a) && on_centre(c) && (on_centre(b) || on_centre(d)));
        // (+x) x (+z) = -y: outward on starboard; reversed on port.
        std::array<std::array<int, 3>, 2> t =
            ac ? std::array<std::array<int, 3>, 2>{{{a, b, c}, {a, c, d}}}
               : std::array<std::array<int, 3>, 2>{{{a, b, d}, {b, c, d}}};
        for (auto& tr : t) {
          if (s == 0) std::swap(tr[1], tr[2]);
          m.add_triangle(tr[0], tr[1], tr[2]);
        }
      }
  // Keel, stem and stern lines (zero breadth) are shared by both sides.
  return weld(m, 1e-9 * (L + B + T));
}

Mesh hemisphere_wetted(double a, const Vector3d& c, int n_theta, int n_phi) {
  Mesh m;
  const double pi = std::numbers::pi;
  add_grid(m, n_theta, n_phi, [&](double u, double v) {
    const double th = pi / 2 + (pi / 2) * u, ph = 2 * pi * v;
    return Vector3d(c + Vector3d(a * std::sin(th) * std::cos(ph), a * std::sin(th) * std::sin(ph),
                                 a * std::cos(th)));
  }, false);
  return weld(m, 1e-9 * a);
}

}  // namespace broach::primitives

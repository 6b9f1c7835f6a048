#include "solver/radiation/waterplane_lid.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "solver/radiation/panel_curvature.hpp"

namespace broach::radiation {
using Eigen::Vector3d;

std::vector<SourcePanel> waterplane_lid(const std::vector<SourcePanel>& body, double z_tol,
                                        double panel_size, std::size_t max_panels) {
  const auto ids = panel_corner_ids(body);
  // Directed boundary edges in z = 0: edges used by one panel only.
  std::map<std::pair<int, int>, int> use;
  for (std::size_t i = 0; i < body.size(); ++i)
    for (int e = 0; e < 3; ++e) ++use[std::minmax(ids[i][e], ids[i][(e + 1) % 3])];
  std::map<int, std::pair<int, Vector3d>> next;  // start id -> (end id, start point)
  std::map<int, Vector3d> point;
  for (std::size_t i = 0; i < body.size(); ++i)
    for (int e = 0; e < 3; ++e) {
      const int a = ids[i][e], b = ids[i][(e + 1) % 3];
      const Vector3d &pa = body[i].vertex[e], &pb = body[i].vertex[(e + 1) % 3];
      if (use[std::minmax(a, b)] != 1 || std::abs(pa.z()) > z_tol || std::abs(pb.z()) > z_tol)
        continue;
      next[a] = {b, pa};
      point[a] = pa;
      point[b] = pb;
    }
  std::vector<SourcePanel> lid;
  while (!next.empty()) {
    std::vector<Vector3d> loop;
    int start = next.begin()->first, at = start;
    while (true) {
      auto it = next.find(at);
      if (it == next.end()) break;
      loop.push_back(Vector3d(it->second.second.x(), it->second.second.y(), 0.0));
      const int to = it->second.first;
      next.erase(it);
      at = to;
      if (at == start) break;
    }
    if (loop.size() < 3) continue;
    // Area centroid of the polygon (shoelace) and the star-shape check.
    double a2 = 0.0;
    Vector3d c = Vector3d::Zero();
    for (std::size_t j = 0; j < loop.size(); ++j) {
      const Vector3d &p = loop[j], &q = loop[(j + 1) % loop.size()];
      const double cr = p.x() * q.y() - q.x() * p.y();
      a2 += cr;
      c += cr * (p + q);
    }
    if (std::abs(a2) <= 0.0) continue;
    c /= 3.0 * a2;
    c.z() = 0.0;
    double mean_r = 0.0, mean_h = 0.0;
    for (std::size_t j = 0; j < loop.size(); ++j) {
      const Vector3d &p = loop[j], &q = loop[(j + 1) % loop.size()];
      const double cr = (p - c).x() * (q - c).y() - (q - c).x() * (p - c).y();
      if (cr * a2 <= 0.0)
        throw std::invalid_argument(
            "frequency-domain panel method: the waterline is not star-shaped about its centroid; "
            "switch off irregular_frequency_lid");
      mean_r += (p - c).norm();
      mean_h += (q - p).norm();
    }
    mean_r /= loop.size();
    mean_h /= loop.size();
    // Lid spacing: the waterline's own edge length (or `panel_size`), coarsened if the lid
    // would exceed `max_panels` (n boundary points × (2 rings − 1) ≈ 2 P r̄ / h² panels).
    double perimeter = 0.0;
    for (std::size_t j = 0; j < loop.size(); ++j) perimeter += (loop[(j + 1) % loop.size()] - loop[j]).norm();
    double h = panel_size > 0.0 ? panel_size : mean_h;
    if (max_panels > 0)
      h = std::max(h, std::sqrt(2.0 * perimeter * mean_r / static_cast<double>(max_panels)));
    // Boundary points: the loop vertex nearest (in arc length) to each of n equally spaced
    // stations, n even, counted from the vertex on y = 0 with the largest x (the bow) when
    // there is one. Stations k and n − k are mirror images on a y-symmetric loop, and so are
    // their nearest vertices, which keeps the lid y-symmetric. With h the mean edge, every
    // vertex is kept.
    std::size_t s0 = 0;
    for (std::size_t j = 0; j < loop.size(); ++j)
      if (std::abs(loop[j].y()) <= z_tol &&
          (std::abs(loop[s0].y()) > z_tol || loop[j].x() > loop[s0].x()))
        s0 = j;
    std::vector<double> arc(loop.size() + 1, 0.0);  // arc length from s0
    for (std::size_t j = 0; j < loop.size(); ++j)
      arc[j + 1] = arc[j] + (loop[(s0 + j + 1) % loop.size()] - loop[(s0 + j) % loop.size()]).norm();
    const std::size_t n = std::max<std::size_t>(
        4, 2 * static_cast<std::size_t>(std::lround(0.5 * perimeter / h)));
    std::vector<Vector3d> boundary;
    for (std::size_t k = 0, j = 0; k < n; ++k) {
      const double t = perimeter * static_cast<double>(k) / static_cast<double>(n);
      while (j + 1 <= loop.size() && std::abs(arc[j + 1] - t) < std::abs(arc[j] - t)) ++j;
      const Vector3d& v = loop[(s0 + j) % loop.size()];
      if (boundary.empty() || (v - boundary.back()).norm() > z_tol) boundary.push_back(v);
    }
    if (boundary.size() > 1 && (boundary.front() - boundary.back()).norm() <= z_tol) boundary.pop_back();
    const int rings = std::max(1, static_cast<int>(std::lround(mean_r / h)));
    auto ring = [&](int r, std::size_t j) {
      return Vector3d(c + (static_cast<double>(r) / rings) * (boundary[j % boundary.size()] - c));
    };
    const std::size_t m = boundary.size();
    for (std::size_t j = 0; j < m; ++j) {
      lid.push_back(make_source_panel(c, ring(1, j), ring(1, j + 1)));
      for (int r = 1; r < rings; ++r) {
        // Each quad is split along the diagonal that its mirror image in y = 0 also uses
        // (the image of quad j's diagonal (r, j)-(r+1, j+1) is the other diagonal of the
        // image quad), so a y-symmetric waterline gives a y-symmetric lid.
        const Vector3d a = ring(r, j), b = ring(r + 1, j), cc = ring(r + 1, j + 1), d = ring(r, j + 1);
        if ((a + b + cc + d).y() >= 0.0) {
          lid.push_back(make_source_panel(a, b, cc));
          lid.push_back(make_source_panel(a, cc, d));
        } else {
          lid.push_back(make_source_panel(a, b, d));
          lid.push_back(make_source_panel(b, cc, d));
        }
      }
    }
  }
  return lid;
}

}  // namespace broach::radiation

#include "solver/geometry/mesh_quality.hpp"

#include <algorithm>
#include <cmath>

namespace broach {

PanelQuality panel_quality(const Mesh& mesh, std::size_t panel) {
  const auto& t = mesh.triangles[panel];
  const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
  PanelQuality q;
  q.panel = panel;
  q.area_m2 = 0.5 * (b - a).cross(c - a).norm();
  q.longest_edge_m = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  q.aspect_ratio = q.area_m2 > 0 ? std::sqrt(3.0) * q.longest_edge_m * q.longest_edge_m / (4.0 * q.area_m2)
                                 : INFINITY;
  q.centroid = (a + b + c) / 3.0;
  return q;
}

MeshQuality mesh_quality(const Mesh& mesh, std::size_t worst) {
  std::vector<PanelQuality> all;
  for (std::size_t k = 0; k < mesh.size(); ++k)
    if (!mesh.is_internal(k)) all.push_back(panel_quality(mesh, k));
  MeshQuality m;
  m.panels = all.size();
  if (all.empty()) return m;
  const auto value_at = [](std::vector<double> v, double f) {
    const auto k = static_cast<std::size_t>(std::floor(f * static_cast<double>(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  };
  std::vector<double> area, aspect;
  for (const auto& q : all) {
    area.push_back(q.area_m2);
    aspect.push_back(q.aspect_ratio);
  }
  m.area_min_m2 = *std::min_element(area.begin(), area.end());
  m.area_max_m2 = *std::max_element(area.begin(), area.end());
  m.area_median_m2 = value_at(area, 0.5);
  m.aspect_median = value_at(aspect, 0.5);
  m.aspect_p99 = value_at(aspect, 0.99);
  m.aspect_max = *std::max_element(aspect.begin(), aspect.end());
  const double min_area = std::max(kMinPanelArea_m2, kMinPanelAreaOfMedian * m.area_median_m2);
  for (const auto& q : all) {
    m.too_elongated += q.aspect_ratio > kMaxAspectRatio ? 1 : 0;
    m.too_small += q.area_m2 < min_area ? 1 : 0;
  }
  const std::size_t n = std::min(worst, all.size());
  // Ties broken by panel index: the same report on every machine.
  auto by_aspect = all;
  std::partial_sort(by_aspect.begin(), by_aspect.begin() + static_cast<std::ptrdiff_t>(n), by_aspect.end(),
                    [](const PanelQuality& x, const PanelQuality& y) {
                      return x.aspect_ratio != y.aspect_ratio ? x.aspect_ratio > y.aspect_ratio : x.panel < y.panel;
                    });
  m.worst_aspect.assign(by_aspect.begin(), by_aspect.begin() + static_cast<std::ptrdiff_t>(n));
  auto by_area = all;
  std::partial_sort(by_area.begin(), by_area.begin() + static_cast<std::ptrdiff_t>(n), by_area.end(),
                    [](const PanelQuality& x, const PanelQuality& y) {
                      return x.area_m2 != y.area_m2 ? x.area_m2 < y.area_m2 : x.panel < y.panel;
                    });
  m.smallest.assign(by_area.begin(), by_area.begin() + static_cast<std::ptrdiff_t>(n));
  return m;
}

}  // namespace broach

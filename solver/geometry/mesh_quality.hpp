#pragma once
// Panel quality as panel codes see it (WAMIT, NEMOH, Capytaine and broach's own panel
// method): the area and aspect ratio of each triangle, the range over the mesh and the
// worst panels. `broach hull --mesh-quality` reports it for the case meshes or any mesh.
//
// Aspect ratio of a triangle: its longest edge over its shortest height, scaled so that the
// equilateral triangle has 1: AR = √3 ℓ_max² / (4 A). A right isosceles triangle has √3,
// the halves of a 1 × 4 rectangle 3.7; a needle of 1 m by 1 mm has about 870.
//
// The limits a mesh of broach must meet (checked on every case mesh by the tests):
//   - area ≥ 1e-7 m² (NEMOH's pre-processor refuses smaller panels) and ≥ 1e-4 of the
//     median panel;
//   - aspect ratio ≤ kMaxAspectRatio. Panels of a lofted hull are long where the hull is
//     narrow (the bottom near the stem: 17 mm of girth by 0.31 m between stations at 60
//     panels along, AR ≈ 15), and the waterline cut leaves some thin panels (AR up to 44
//     on the case meshes); a needle is far beyond.
#include <cstddef>
#include <vector>

#include "solver/geometry/mesh.hpp"

namespace broach {

inline constexpr double kMinPanelArea_m2 = 1e-7;
inline constexpr double kMinPanelAreaOfMedian = 1e-4;
inline constexpr double kMaxAspectRatio = 60.0;

struct PanelQuality {
  std::size_t panel = 0;  ///< index into mesh.triangles
  double area_m2 = 0;
  double aspect_ratio = 0;
  double longest_edge_m = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

struct MeshQuality {
  std::size_t panels = 0;  ///< non-internal triangles considered
  double area_min_m2 = 0, area_median_m2 = 0, area_max_m2 = 0;
  double aspect_median = 0, aspect_p99 = 0, aspect_max = 0;
  std::vector<PanelQuality> worst_aspect;  ///< highest aspect ratio first
  std::vector<PanelQuality> smallest;      ///< smallest area first
  std::size_t too_elongated = 0;           ///< aspect ratio above kMaxAspectRatio
  std::size_t too_small = 0;               ///< area below either area limit
  bool meets_limits() const { return too_elongated == 0 && too_small == 0; }
};

/// The quality of every non-internal triangle of `mesh` and its `worst` worst panels of
/// each kind. An empty mesh gives zero panels.
PanelQuality panel_quality(const Mesh& mesh, std::size_t panel);
MeshQuality mesh_quality(const Mesh& mesh, std::size_t worst = 5);

}  // namespace broach

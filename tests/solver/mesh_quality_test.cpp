// Panel quality (solver/geometry/mesh_quality): the aspect-ratio definition on triangles
// whose value is known, and the limits on every case mesh a panel code would be given.
#include "solver/geometry/mesh_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/bem_case.hpp"
#include "solver/case.hpp"
#include "tests/solver/knrm_craft.hpp"

namespace broach {
namespace {

Mesh one_triangle(Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d c) {
  Mesh m;
  m.add_triangle(m.add_vertex(a), m.add_vertex(b), m.add_vertex(c));
  return m;
}

// AR = √3 ℓ_max²/(4A): 1 for the equilateral triangle, √3 for the right isosceles one,
// √3·17/8 for half a 1 × 4 rectangle. Exact to round-off.
TEST(PanelAspectRatio, KnownTrianglesHaveTheirClosedFormValues) {
  const double s3 = std::sqrt(3.0);
  EXPECT_NEAR(panel_quality(one_triangle({0, 0, 0}, {1, 0, 0}, {0.5, s3 / 2, 0}), 0).aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(panel_quality(one_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 0).aspect_ratio, s3, 1e-12);
  EXPECT_NEAR(panel_quality(one_triangle({0, 0, 0}, {4, 0, 0}, {0, 1, 0}), 0).aspect_ratio, s3 * 17.0 / 8.0, 1e-12);
  const MeshQuality needle = mesh_quality(one_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 1e-3, 0}));
  EXPECT_EQ(needle.too_elongated, 1u);
  EXPECT_FALSE(needle.meets_limits());
}

// The report on every variant's case meshes at 20, 30 and 60 panels along (the closed hull
// and the mean wetted surface at rest that the panel method solves on): each panel is
// counted, the worst panels are the ones that break the limits, and the limits are told
// apart exactly. The case meshes do not meet the limits yet at 60 panels along (needles at
// the stem, slivers at the waterline, the fan at the transom's top: docs/bem.md); the
// figures are printed for that record.
TEST(CaseMeshQuality, ReportCountsEveryPanelAndNamesTheWorstOnes) {
  const Case& c = testing::knrm_case();
  for (const Variant& v : c.variants)
    for (int n : {20, 30, 60}) {
      const CraftModel m = build_craft(c, v, c.mesh.with_panels_along(n));
      const CaseWettedSurface w = case_wetted_surface(c, v.name, n);
      for (const auto& [what, mesh] : {std::pair{"hull", &m.mesh_h}, std::pair{"wetted", &w.wetted_w}}) {
        const MeshQuality q = mesh_quality(*mesh);
        std::printf("%s %d %s: %zu panels, area %.3g..%.3g m2 (median %.3g), AR median %.2f p99 %.1f max %.1f at (%.3f, %.3f, %.3f)\n",
                    v.name.c_str(), n, what, q.panels, q.area_min_m2, q.area_max_m2, q.area_median_m2,
                    q.aspect_median, q.aspect_p99, q.aspect_max, q.worst_aspect.front().centroid.x(),
                    q.worst_aspect.front().centroid.y(), q.worst_aspect.front().centroid.z());
        std::size_t counted = 0, elongated = 0, small = 0;
        const double min_area = std::max(kMinPanelArea_m2, kMinPanelAreaOfMedian * q.area_median_m2);
        for (std::size_t k = 0; k < mesh->size(); ++k) {
          if (mesh->is_internal(k)) continue;
          const PanelQuality p = panel_quality(*mesh, k);
          ++counted;
          elongated += p.aspect_ratio > kMaxAspectRatio ? 1 : 0;
          small += p.area_m2 < min_area ? 1 : 0;
          EXPECT_LE(p.aspect_ratio, q.aspect_max);
          EXPECT_GE(p.area_m2, q.area_min_m2);
        }
        EXPECT_EQ(q.panels, counted);
        EXPECT_EQ(q.too_elongated, elongated);
        EXPECT_EQ(q.too_small, small);
        ASSERT_EQ(q.worst_aspect.size(), 5u);
        EXPECT_EQ(q.worst_aspect.front().aspect_ratio, q.aspect_max);
        EXPECT_EQ(q.smallest.front().area_m2, q.area_min_m2);
        EXPECT_LE(q.aspect_median, q.aspect_p99);
      }
    }
}

}  // namespace
}  // namespace broach

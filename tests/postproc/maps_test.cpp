// broach maps' numbers (postproc/maps.hpp): which planes a sweep gives, the CSV behind each
// figure, the index the plotting script reads, and the reference-boundaries file format.
#include "postproc/maps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "synthetic_store.hpp"

namespace broach::postproc {
namespace {

namespace fs = std::filesystem;
using testing::Behaviour;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Cell cell(double Fr, double H, double L, double heading, const std::string& variant = "bare") {
  Cell c;
  c.point.variant = variant;
  c.point.Fr = Fr;
  c.point.H_over_lambda = H;
  c.point.lambda_over_L = L;
  c.point.heading_deg = heading;
  return c;
}

TEST(MapPlanes, LambdaPlanesPerSteepnessAndSteepnessPlanesPerLambdaPerHeadingAndVariant) {
  std::vector<Cell> cells;
  for (double Fr : {0.3, 0.4})
    for (double H : {0.03, 0.06})
      for (double L : {1.0, 1.2, 1.5})
        for (double h : {0.0, 20.0}) cells.push_back(cell(Fr, H, L, h));
  const auto planes = map_planes(cells);
  int lambda_planes = 0, H_planes = 0;
  for (const auto& p : planes) {
    if (p.axis == PlaneAxis::lambda_over_L) {
      ++lambda_planes;
      EXPECT_EQ(p.x_values, (std::vector<double>{1.0, 1.2, 1.5}));
      EXPECT_EQ(p.cells.size(), 6u);
    } else {
      ++H_planes;
      EXPECT_EQ(p.x_values, (std::vector<double>{0.03, 0.06}));
      EXPECT_EQ(p.cells.size(), 4u);
    }
    EXPECT_EQ(p.Fr_values, (std::vector<double>{0.3, 0.4}));
  }
  EXPECT_EQ(lambda_planes, 2 * 2);  // 2 H/λ x 2 headings
  EXPECT_EQ(H_planes, 3 * 2);       // 3 λ/L x 2 headings
  // A sweep at one H/λ gives no (Fr, H/λ) planes; heading 0 is a surf map, 20° both kinds.
  std::vector<Cell> one_H;
  for (double L : {1.0, 2.0})
    for (double h : {0.0, 20.0}) one_H.push_back(cell(0.3, 0.06, L, h));
  const auto p1 = map_planes(one_H);
  ASSERT_EQ(p1.size(), 2u);
  EXPECT_EQ(p1[0].tag(), "bare_heading0_lambda_at_H0.06");
  EXPECT_EQ(map_kinds(p1[0]), std::vector<LabelKind>{LabelKind::surf});
  EXPECT_EQ(map_kinds(p1[1]), (std::vector<LabelKind>{LabelKind::broach, LabelKind::surf}));
}

TEST(MapsFiles, EveryFigureHasItsCsvAndTheIndexNamesThem) {
  const auto dir = testing::scratch();
  // none below Fr 0.3, marginal from 0.3, surf-riding above (λ/L 1 and 2, headings 0, 20).
  auto runs = testing::synthetic_map({0.2, 0.3, 0.4}, {1.0, 2.0}, 0, [](double Fr, double) {
    if (Fr < 0.25) return Behaviour{0.5, 0.7};
    if (Fr < 0.35) return Behaviour{0.8, 0.95};
    return Behaviour{1.0, 1.0, true};
  });
  auto broach = testing::synthetic_map({0.2, 0.3, 0.4}, {1.0, 2.0}, 20, [](double Fr, double) {
    return Fr > 0.35 ? Behaviour{1.0, 1.0, true, 30, true} : Behaviour{0.5, 0.7, false, 10, true};
  });
  runs.insert(runs.end(), broach.begin(), broach.end());
  testing::write_synthetic_store(dir / "s.h5", runs);
  const SweepOutcomes s = classify_store(dir / "s.h5");
  const auto ref_file = dir / "ref.csv";
  std::ofstream(ref_file)
      << "# digitised for the "
         "test\ncurve,axis,fixed,x,Fr,map\nMaki,lambda_over_L,0.06,1.0,0.31,surf\n"
         "Maki,lambda_over_L,0.06,2.0,0.38,surf\n";
  const auto ref = read_reference_curves(ref_file);
  const MapsResult r = write_maps(s, dir / "maps", ref);

  const auto& figs = r.index["figures"];
  std::set<std::string> names;
  for (const auto& f : figs) {
    names.insert(f["name"].get<std::string>());
    EXPECT_TRUE(fs::exists(dir / "maps" / f["cells_csv"].get<std::string>()));
    EXPECT_TRUE(fs::exists(dir / "maps" / f["lines_csv"].get<std::string>()));
  }
  for (const char* n :
       {"surf_map_bare_heading0_lambda_at_H0.06", "broach_map_bare_heading20_lambda_at_H0.06",
        "surf_map_bare_heading20_lambda_at_H0.06",
        "speed_vs_celerity_bare_heading0_lambda_at_H0.06",
        "speed_vs_calm_bare_heading0_lambda_at_H0.06"})
    EXPECT_TRUE(names.count(n)) << n;

  // The plane CSV: one row per cell of the plane, its regime columns.
  const std::string plane = slurp(dir / "maps" / "plane_bare_heading0_lambda_at_H0.06.csv");
  EXPECT_EQ(
      plane.rfind("variant,heading_deg,Fr,H_over_lambda,lambda_over_L,x,status,surf,broach,", 0),
      0u);
  EXPECT_NE(plane.find("bare,0,0.3,0.06,2,2,completed,marginal,none,"), std::string::npos) << plane;
  EXPECT_EQ(std::count(plane.begin(), plane.end(), '\n'), 1 + 6);

  // The lines: U0 = c exactly on the formula, the computed boundaries, the reference curve.
  const std::string lines =
      slurp(dir / "maps" / "surf_map_bare_heading0_lambda_at_H0.06_lines.csv");
  EXPECT_NE(lines.find("U0 = c,celerity,1," + exact_text(celerity_froude(1.0))), std::string::npos);
  EXPECT_NE(lines.find("U0 = c,celerity,2," + exact_text(celerity_froude(2.0))), std::string::npos);
  EXPECT_NE(lines.find("none → marginal,boundary,1,"), std::string::npos) << lines;
  EXPECT_NE(lines.find("marginal → surf-riding,boundary,2,"), std::string::npos) << lines;
  EXPECT_NE(lines.find("Maki,reference,1,0.31"), std::string::npos);
  // ... but the reference marked "surf" is not on the broaching map.
  EXPECT_EQ(
      slurp(dir / "maps" / "broach_map_bare_heading20_lambda_at_H0.06_lines.csv").find("Maki"),
      std::string::npos);

  // Boundaries as numbers: the peak crosses 0.9 c between 0.7 c at 0.2 and 0.95 c at 0.3.
  const std::string b = slurp(dir / "maps" / "boundaries.csv");
  const std::string key = "bare,0,0.06,1,surf,none,marginal,";
  const auto at = b.find(key);
  ASSERT_NE(at, std::string::npos) << b;
  EXPECT_NEAR(std::stod(b.substr(at + key.size())), 0.2 + 0.1 * (0.9 - 0.7) / (0.95 - 0.7), 1e-12);
  EXPECT_NE(b.find("bare,20,0.06,1,broach,none,broach,"), std::string::npos) << b;
}

TEST(ReferenceCurves, BadRowsAreReportedWithTheirLineNumbers) {
  const auto dir = testing::scratch();
  const auto f = dir / "ref.csv";
  std::ofstream(f)
      << "curve,axis,fixed,x,Fr\nMaki,lambda_over_L,0.06,1.0,0.3\n\nMaki,lambda,0.06,1.5,0.3\n"
         "Thomas,H_over_lambda,1.2,abc,0.4\nThomas,H_over_lambda,1.2,0.05\n";
  try {
    read_reference_curves(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u);
    EXPECT_EQ(e.issues()[0].where, f.string() + " line 4");
    EXPECT_NE(e.issues()[0].message.find("axis"), std::string::npos);
    EXPECT_EQ(e.issues()[1].where, f.string() + " line 5");
    EXPECT_NE(e.issues()[1].message.find("x: not a number"), std::string::npos);
    EXPECT_EQ(e.issues()[2].where, f.string() + " line 6");
  }
  std::ofstream(f) << "name,x,Fr\nMaki,1,0.3\n";
  EXPECT_THROW(read_reference_curves(f), InputError);
}


// The app layer passes the craft's analytical thresholds in as "threshold" curves; a curve
// belongs only on the planes of its variant and heading, and its distance to the simulated
// capture boundary is the curve, interpolated linearly at the line, minus the boundary.
TEST(ThresholdCurves, DrawnOnlyOnTheirVariantAndHeadingPlanes) {
  Plane p;
  p.variant = "bare";
  p.heading_deg = 0;
  p.axis = PlaneAxis::lambda_over_L;
  p.fixed = 0.06;
  ReferenceCurve c;
  c.axis = PlaneAxis::lambda_over_L;
  c.fixed = 0.06;
  c.variant = "bare";
  c.heading_deg = 0.0;
  EXPECT_TRUE(curve_on_plane(c, p));
  p.heading_deg = 20;
  EXPECT_FALSE(curve_on_plane(c, p));
  p.heading_deg = 0;
  p.variant = "skegs";
  EXPECT_FALSE(curve_on_plane(c, p));
  c.variant.reset();  // a published curve: every variant
  EXPECT_TRUE(curve_on_plane(c, p));
  p.fixed = 0.08;
  EXPECT_FALSE(curve_on_plane(c, p));
}

TEST(ThresholdCurves, DistanceIsTheInterpolatedLineMinusTheCaptureBoundary) {
  GridLine g;
  g.fixed.variant = "bare";
  g.fixed.heading_deg = 0;
  g.fixed.H_over_lambda = 0.06;
  g.fixed.lambda_over_L = 1.25;
  Boundary to_marginal{LabelKind::surf, "none", "marginal", 0.27, 0.25, 0.30, "midpoint"};
  Boundary capture{LabelKind::surf, "marginal", "surf-riding", 0.325, 0.30, 0.35, "midpoint"};
  Boundary blocking{LabelKind::surf, "surf-riding", "wave-blocking", 0.446, 0.4, 0.45, "U0 = c"};
  g.boundaries = {to_marginal, capture, blocking};
  GridLine far = g;  // a line the curve does not cover
  far.fixed.lambda_over_L = 3.0;
  GridLine heading20 = g;
  heading20.fixed.heading_deg = 20;

  ReferenceCurve het;
  het.name = "het";
  het.axis = PlaneAxis::lambda_over_L;
  het.fixed = 0.06;
  het.variant = "bare";
  het.heading_deg = 0.0;
  het.line_kind = "threshold";
  het.x = {1.5, 1.0};  // unsorted on purpose
  het.Fr = {0.31, 0.30};
  ReferenceCurve published = het;  // a reference curve gives no distance
  published.line_kind = "reference";
  // The same line on the (Fr, H/λ) plane through it: counted once.
  ReferenceCurve het_h = het;
  het_h.axis = PlaneAxis::H_over_lambda;
  het_h.fixed = 1.25;
  het_h.x = {0.05, 0.07};
  het_h.Fr = {0.31, 0.30};

  const auto d = threshold_distances({g, far, heading20}, {het, published, het_h});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].curve, "het");
  EXPECT_DOUBLE_EQ(d[0].Fr_simulated, 0.325);
  EXPECT_NEAR(d[0].Fr_threshold, 0.305, 1e-12);  // halfway between 1.0 and 1.5
  EXPECT_NEAR(d[0].distance(), -0.020, 1e-12);
  EXPECT_NEAR(d[0].grid_step_Fr, 0.05, 1e-12);
  std::ostringstream os;
  print_threshold_distances(os, d);
  EXPECT_NE(os.str().find("bare, het: 1 line, mean -0.020"), std::string::npos) << os.str();
}

}  // namespace
}  // namespace broach::postproc

// Regime boundaries as numbers (postproc/boundaries.hpp): on synthetic maps whose metrics are
// linear in Fr, so the boundary is known in closed form and the interpolation must be exact.
#include "postproc/boundaries.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace broach::postproc {
namespace {

LinePoint surf_point(double Fr, const std::string& label, double mean_pct, double peak) {
  LinePoint p;
  p.x = Fr;
  p.surf = label;
  p.broach = "none";
  p.mean_speed_vs_celerity_pct = mean_pct;
  p.peak_speed_over_celerity = peak;
  p.max_heading_dev_deg = 0;
  return p;
}

// Synthetic map on (Fr, λ/L): the peak speed over the settled part is
//   peak / c = 0.9 + 2 (Fr − Fr_m(λ/L)),  Fr_m = 0.185 + 0.08 λ/L,
// so "marginal begins" must come out at exactly Fr_m on every line; the mean speed is
//   ū / c = 0.99 + 1.5 (Fr − Fr_s(λ/L)),  Fr_s = 0.31 + 0.05 λ/L,
// so "surf-riding begins" must come out at exactly Fr_s; and surf-riding turns into
// wave-blocking at U0 = c, Fr = sqrt((λ/L)/2π), exactly. No grid point lies on a boundary.
TEST(BoundaryExtraction, SyntheticMapWithKnownBoundariesIsInterpolatedExactly) {
  const std::vector<double> Frs = {0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60};
  for (double L : {1.0, 1.25, 1.5, 1.75, 2.0}) {
    const double Fr_m = 0.185 + 0.08 * L, Fr_s = 0.31 + 0.05 * L,
                 Fr_c = std::sqrt(L / (2 * std::acos(-1.0)));
    std::vector<Cell> cells;
    for (double Fr : Frs) {
      Cell c;
      c.point.variant = "bare";
      c.point.lambda_over_L = L;
      c.point.H_over_lambda = 0.06;
      c.point.Fr = Fr;
      c.labelled = true;
      c.broach = "none";
      c.max_heading_dev_deg = 1;
      c.peak_speed_over_celerity = 0.9 + 2 * (Fr - Fr_m);
      const double mean = 0.99 + 1.5 * (Fr - Fr_s);
      c.mean_speed_vs_celerity_pct = 100 * (mean - 1);
      // The labels the classifier would give these metrics (tolerance 1 %, threshold 0.9).
      if (mean >= 0.99)
        c.surf = Fr <= Fr_c ? "surf-riding" : "wave-blocking";
      else
        c.surf = c.peak_speed_over_celerity >= 0.9 ? "marginal" : "none";
      cells.push_back(c);
    }
    const auto lines = grid_lines(cells);
    ASSERT_EQ(lines.size(), 1u);
    std::map<std::string, Boundary> by_to;
    for (const auto& b : lines[0].boundaries) by_to[b.to] = b;
    SCOPED_TRACE("lambda/L = " + std::to_string(L));
    ASSERT_TRUE(by_to.count("marginal"));
    EXPECT_NEAR(by_to["marginal"].at, Fr_m, 1e-12);
    EXPECT_EQ(by_to["marginal"].rule, "peak_speed_over_celerity = 0.9");
    // The capture begins at Fr_s, as surf-riding, or as wave-blocking when the first captured
    // grid point is already above U0 = c (λ/L = 1: Fr_s = 0.36, grid point 0.40 > 0.399).
    const Boundary& capture = lines[0].boundaries[1];
    EXPECT_EQ(capture.from, "marginal");
    double first_captured = 1;
    for (double Fr : Frs)
      if (Fr > Fr_s) first_captured = std::min(first_captured, Fr);
    EXPECT_EQ(capture.to, first_captured > Fr_c ? "wave-blocking" : "surf-riding");
    EXPECT_NEAR(capture.at, Fr_s, 1e-12);
    EXPECT_EQ(capture.rule, "mean_speed_over_celerity = 0.99");
    if (capture.to == "surf-riding") {
      ASSERT_TRUE(by_to.count("wave-blocking"));
      EXPECT_DOUBLE_EQ(by_to["wave-blocking"].at, Fr_c);
      EXPECT_EQ(by_to["wave-blocking"].rule, "U0 = c");
    }
    EXPECT_EQ(lines[0].first_surf, "none");
  }
}

// Broaching boundary: none → broach where max |ψ_dev| crosses 20° (Table 5), linear in Fr.
TEST(BoundaryExtraction, BroachBeginsWhereMaxHeadingDeviationCrossesTwentyDegrees) {
  std::vector<LinePoint> pts;
  for (double Fr : {0.3, 0.4, 0.5}) {
    LinePoint p = surf_point(Fr, "surf-riding", 0, 1);
    p.max_heading_dev_deg = 10 + 40 * (Fr - 0.3);  // 10° at 0.3, 14° at 0.4
    p.broach = "none";
    pts.push_back(p);
  }
  pts[2].max_heading_dev_deg = 26;  // 14 at 0.4, 26 at 0.5: 20° at Fr = 0.45
  pts[2].broach = "broach";
  const auto b = line_boundaries(LabelKind::broach, pts, celerity_froude(1.2));
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].from, "none");
  EXPECT_EQ(b[0].to, "broach");
  EXPECT_NEAR(b[0].at, 0.45, 1e-12);
  EXPECT_EQ(b[0].rule, "max_heading_dev_deg = 20");
}

// Marginal → broach differs only in the yaw acceleration, which has no continuous metric:
// the midpoint of the two grid points.
TEST(BoundaryExtraction, MarginalToBroachIsTheMidpoint) {
  LinePoint a = surf_point(0.35, "surf-riding", 0, 1), b = surf_point(0.40, "surf-riding", 0, 1);
  a.broach = "marginal";
  b.broach = "broach";
  a.max_heading_dev_deg = 25;
  b.max_heading_dev_deg = 30;
  const auto r = line_boundaries(LabelKind::broach, {b, a}, celerity_froude(1.2));  // any order in
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].at, 0.375);
  EXPECT_EQ(r[0].rule, "midpoint");
  EXPECT_DOUBLE_EQ(r[0].below, 0.35);
  EXPECT_DOUBLE_EQ(r[0].above, 0.40);
}

// A label change the metric does not explain (a capture lost to the 5 % band while the mean
// is within 1 %): the metrics do not bracket the threshold, so the midpoint.
TEST(BoundaryExtraction, MetricThatDoesNotBracketTheThresholdFallsBackToTheMidpoint) {
  const auto r = line_boundaries(
      LabelKind::surf,
      {surf_point(0.3, "marginal", -0.5, 0.97), surf_point(0.4, "surf-riding", -0.2, 1.0)}, celerity_froude(1.5));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].at, 0.35);
  EXPECT_EQ(r[0].rule, "midpoint");
}

// Overtaking begins where the mean speed exceeds c by the capture tolerance (1.01 c).
TEST(BoundaryExtraction, OvertakingBeginsWhereMeanSpeedReachesOnePointZeroOneC) {
  const auto r = line_boundaries(
      LabelKind::surf,
      {surf_point(0.5, "wave-blocking", 0.0, 1.0), surf_point(0.6, "overtaking", 4.0, 1.1)}, celerity_froude(1.0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].at, 0.525, 1e-12);  // 0 % → 4 % over 0.1: 1 % at a quarter
  EXPECT_EQ(r[0].rule, "mean_speed_over_celerity = 1.01");
}

// Unlabelled points (failed runs) are skipped: the boundary is interpolated across them.
TEST(BoundaryExtraction, UnlabelledCellsAreSkipped) {
  std::vector<Cell> cells(3);
  const double peaks[] = {0.8, 0.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    cells[i].point.variant = "bare";
    cells[i].point.lambda_over_L = 1;
    cells[i].point.Fr = 0.2 + 0.1 * i;
    cells[i].labelled = i != 1;
    cells[i].surf = i == 0 ? "none" : "marginal";
    cells[i].broach = "none";
    cells[i].peak_speed_over_celerity = peaks[i];
    cells[i].mean_speed_vs_celerity_pct = -40;
  }
  const auto lines = grid_lines(cells);
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].points.size(), 2u);
  ASSERT_EQ(lines[0].boundaries.size(), 1u);
  EXPECT_NEAR(lines[0].boundaries[0].at, 0.3, 1e-12);  // 0.8 at 0.2, 1.0 at 0.4: 0.9 at 0.3
}

// Along λ/L at a fixed Fr the same rules hold in λ/L, and surf-riding turns into
// wave-blocking where the celerity falls to U0: c = sqrt(gλ/2π) = U0 ⇔ λ/L = 2π Fr².
// Synthetic: mean ū/c = 0.99 + 2 (λ/L − 1.3), so the capture begins at λ/L = 1.3 exactly.
TEST(BoundaryExtraction, AlongWaveLengthTheCaptureAndTheCelerityLineAreExact) {
  const double Fr = 0.5, L_c = 2 * std::acos(-1.0) * Fr * Fr;  // 1.5708
  std::vector<Cell> cells;
  for (double L : {1.0, 1.25, 1.5, 1.75, 2.0}) {
    Cell c;
    c.point.variant = "bare";
    c.point.Fr = Fr;
    c.point.H_over_lambda = 0.06;
    c.point.lambda_over_L = L;
    c.labelled = true;
    c.broach = "none";
    c.max_heading_dev_deg = 1;
    const double mean = 0.99 + 2 * (L - 1.3);
    c.mean_speed_vs_celerity_pct = 100 * (mean - 1);
    c.peak_speed_over_celerity = 1;
    // U0 > c on the short waves: wave-blocking when captured, surf-riding on the long ones.
    c.surf = mean < 0.99 ? "marginal" : (L < L_c ? "wave-blocking" : "surf-riding");
    cells.push_back(c);
  }
  const auto lines = grid_lines(cells, {}, LineAxis::lambda_over_L);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].along, LineAxis::lambda_over_L);
  EXPECT_EQ(lines[0].fixed.Fr, Fr);
  EXPECT_TRUE(std::isnan(lines[0].fixed.lambda_over_L));
  ASSERT_EQ(lines[0].boundaries.size(), 2u);
  EXPECT_EQ(lines[0].boundaries[0].to, "wave-blocking");
  EXPECT_NEAR(lines[0].boundaries[0].at, 1.3, 1e-12);
  EXPECT_EQ(lines[0].boundaries[0].rule, "mean_speed_over_celerity = 0.99");
  EXPECT_EQ(lines[0].boundaries[1].to, "surf-riding");
  EXPECT_DOUBLE_EQ(lines[0].boundaries[1].at, L_c);
  EXPECT_EQ(lines[0].boundaries[1].rule, "U0 = c");
  EXPECT_DOUBLE_EQ(celerity_froude(celerity_lambda_over_L(Fr)), Fr);
}

}  // namespace
}  // namespace broach::postproc

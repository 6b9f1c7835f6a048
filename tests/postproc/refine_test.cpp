// Boundary refinement (postproc/refine.hpp) on synthetic label fields whose boundaries are
// known exactly: bisection must bracket each boundary within the tolerance, with
// log2(grid step / tolerance) runs per boundary, and leave lines without a change alone.
#include "postproc/refine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

namespace broach::postproc {
namespace {

// A labeller: (λ/L, Fr) -> (surf, broach).
using Field = std::function<std::pair<std::string, std::string>(double, double)>;

Cell labelled_cell(double L, double Fr, const Field& f) {
  Cell c;
  c.point.variant = "bare";
  c.point.heading_deg = 20;
  c.point.H_over_lambda = 0.06;
  c.point.lambda_over_L = L;
  c.point.Fr = Fr;
  c.status = RunStatus::completed;
  std::tie(c.surf, c.broach) = f(L, Fr);
  c.labelled = true;
  return c;
}

Cell refined_cell(double L, double Fr, const Field& f) {
  Cell c = labelled_cell(L, Fr, f);
  c.on_grid = false;
  return c;
}

// Refines a grid Fr 0.20..0.60 step 0.05 on the given lines to `tol`, labelling each new
// point with the field, as refine_sweep does with real runs; returns every cell.
std::vector<Cell> refine(const std::vector<double>& lines, const Field& f, double tol, int* rounds) {
  sweep::Refinement along_Fr;
  along_Fr.Fr = tol;
  std::vector<Cell> cells;
  for (double L : lines)
    for (int i = 0; i <= 8; ++i) cells.push_back(labelled_cell(L, sweep::round12(0.20 + 0.05 * i), f));
  *rounds = 0;
  for (;;) {
    const auto next = refinement_points(cells, along_Fr);
    if (next.empty()) break;
    ++*rounds;
    for (const auto& p : next) cells.push_back(refined_cell(p.lambda_over_L, p.Fr, f));
  }
  return cells;
}

// The labelled points of one line with the given label, by Fr.
std::vector<double> brackets(const std::vector<Cell>& cells, double L, double boundary) {
  double below = -1, above = 10;
  for (const Cell& c : cells)
    if (c.point.lambda_over_L == L) {
      if (c.point.Fr <= boundary) below = std::max(below, c.point.Fr);
      if (c.point.Fr > boundary) above = std::min(above, c.point.Fr);
    }
  return {below, above};
}

TEST(BoundaryRefinement, BisectsEachBoundaryToTheToleranceWithLog2RunsPerBoundary) {
  // Surf-riding begins at Fr_s = 0.30 + 0.0123 λ/L, a broach at Fr_b = 0.47 − 0.0311 λ/L:
  // no boundary on a grid point or a midpoint.
  const Field f = [](double L, double Fr) {
    return std::make_pair(std::string(Fr >= 0.30 + 0.0123 * L ? "surf-riding" : "none"),
                          std::string(Fr >= 0.47 - 0.0311 * L ? "broach" : "none"));
  };
  const std::vector<double> lines = {1.0, 1.5, 2.0};
  const double tol = 0.005;
  int rounds = 0;
  const std::vector<Cell> cells = refine(lines, f, tol, &rounds);
  // 0.05 -> 0.025 -> 0.0125 -> 0.00625 -> 0.003125: four bisections per boundary.
  EXPECT_EQ(rounds, 4);
  EXPECT_EQ(cells.size(), lines.size() * (9 + 2 * 4));
  for (double L : lines) {
    for (double boundary : {0.30 + 0.0123 * L, 0.47 - 0.0311 * L}) {
      const auto b = brackets(cells, L, boundary);
      EXPECT_LE(b[1] - b[0], tol) << "lambda/L " << L << ", boundary " << boundary;
      EXPECT_LT(b[0], boundary);
      EXPECT_GE(b[1], boundary);
    }
  }
  // The maps' boundaries (grid_lines) now come from the refined brackets.
  for (const GridLine& line : grid_lines(cells))
    for (const Boundary& b : line.boundaries) EXPECT_LE(b.above - b.below, tol) << b.from << "->" << b.to;
}

TEST(BoundaryRefinement, LinesWithoutALabelChangeGetNoRuns) {
  const Field f = [](double, double) { return std::make_pair(std::string("none"), std::string("none")); };
  int rounds = 0;
  EXPECT_EQ(refine({1.0, 1.5}, f, 0.005, &rounds).size(), 18u);
  EXPECT_EQ(rounds, 0);
}

TEST(BoundaryRefinement, TheSurfRidingToWaveBlockingBoundaryIsTheCelerityLineAndIsNotBisected) {
  // Captured on the whole line: surf-riding below U0 = c, wave-blocking above, a boundary
  // known exactly (Fr = sqrt((λ/L)/2π)).
  const Field f = [](double L, double Fr) {
    return std::make_pair(std::string(Fr < std::sqrt(L / (2 * std::acos(-1.0))) ? "surf-riding" : "wave-blocking"),
                          std::string("none"));
  };
  int rounds = 0;
  EXPECT_EQ(refine({1.5}, f, 0.005, &rounds).size(), 9u);
  EXPECT_EQ(rounds, 0);
}

TEST(BoundaryRefinement, AnUnlabelledRunInAnIntervalEndsItsBisection) {
  // A failed run at the midpoint of the only changing interval: no label to bisect with,
  // and no second run at the same point.
  const Field f = [](double, double Fr) {
    return std::make_pair(std::string(Fr >= 0.33 ? "surf-riding" : "none"), std::string("none"));
  };
  std::vector<Cell> cells;
  for (int i = 0; i <= 8; ++i) cells.push_back(labelled_cell(1.5, sweep::round12(0.20 + 0.05 * i), f));
  Cell failed = labelled_cell(1.5, 0.325, f);
  failed.labelled = false;
  failed.surf = failed.broach = "";
  failed.status = RunStatus::failed;
  cells.push_back(failed);
  EXPECT_TRUE(refinement_points(cells, {.Fr = 0.005}).empty());
}

TEST(BoundaryRefinement, NewPointsAreOrderedAndRoundedLikeGridValues) {
  const Field f = [](double L, double Fr) {
    return std::make_pair(std::string(Fr >= 0.31 + 0.01 * L ? "surf-riding" : "none"), std::string("none"));
  };
  std::vector<Cell> cells;
  for (double L : {2.0, 1.0})
    for (int i = 0; i <= 8; ++i) cells.push_back(labelled_cell(L, sweep::round12(0.20 + 0.05 * i), f));
  const auto next = refinement_points(cells, {.Fr = 0.005});
  ASSERT_EQ(next.size(), 2u);
  EXPECT_EQ(next[0].lambda_over_L, 1.0);
  EXPECT_EQ(next[1].lambda_over_L, 2.0);
  EXPECT_EQ(next[0].Fr, 0.325);  // exactly the decimal value, as a grid value would be
  EXPECT_EQ(next[1].Fr, 0.325);
}

// A boundary nearly parallel to the Fr axis: surf-riding for λ/L ≥ 1.4321 whatever Fr, so
// no Fr line sees it, and along λ/L (grid step 0.25) four bisections bracket it to 0.025 on
// every Fr line: 0.25 → 0.125 → 0.0625 → 0.03125 → 0.015625.
TEST(BoundaryRefinement, AlongWaveLengthABoundaryParallelToTheFrAxisIsBracketed) {
  const double L_b = 1.4321;
  const Field f = [&](double L, double) {
    return std::make_pair(std::string(L >= L_b ? "surf-riding" : "none"), std::string("none"));
  };
  std::vector<Cell> cells;
  const std::vector<double> Frs = {0.3, 0.4, 0.5};
  for (double Fr : Frs)
    for (double L : {1.0, 1.25, 1.5, 1.75, 2.0}) cells.push_back(labelled_cell(L, Fr, f));
  int rounds = 0;
  sweep::Refinement tol;
  tol.lambda_over_L = 0.025;
  for (;;) {
    const auto next = refinement_points(cells, tol);
    if (next.empty()) break;
    ++rounds;
    for (const auto& p : next) {
      EXPECT_EQ(p.H_over_lambda, 0.06);
      cells.push_back(refined_cell(p.lambda_over_L, p.Fr, f));
    }
  }
  EXPECT_EQ(rounds, 4);
  EXPECT_EQ(cells.size(), Frs.size() * (5 + 4));
  // Along Fr nothing changes on any line, so an Fr tolerance alone adds nothing.
  EXPECT_TRUE(refinement_points(cells, {.Fr = 0.005}).empty());
  for (const GridLine& line : grid_lines(cells, {}, LineAxis::lambda_over_L)) {
    ASSERT_EQ(line.boundaries.size(), 1u) << "Fr " << line.fixed.Fr;
    EXPECT_LT(line.boundaries[0].below, L_b);
    EXPECT_GE(line.boundaries[0].above, L_b);
    EXPECT_LE(line.boundaries[0].above - line.boundaries[0].below, 0.025);
  }
}

// Both axes at once on a diagonal boundary (surf-riding for Fr ≥ 0.2 + 0.1 λ/L, between
// grid points everywhere): each axis bisects only its lines through grid points, so the
// runs are those of the two refinements apart, not a fill of the plane between them.
TEST(BoundaryRefinement, TwoAxesRefineOnlyTheLinesThroughGridPointsAndDoNotFillThePlane) {
  const Field f = [](double L, double Fr) {
    return std::make_pair(std::string(Fr >= 0.2 + 0.1 * L + 0.0013 ? "surf-riding" : "none"), std::string("none"));
  };
  const auto grid = [&] {
    std::vector<Cell> cells;
    for (double L : {1.0, 1.25, 1.5, 1.75, 2.0})
      for (int i = 0; i <= 8; ++i) cells.push_back(labelled_cell(L, sweep::round12(0.20 + 0.05 * i), f));
    return cells;
  };
  const auto refine_with = [&](const sweep::Refinement& tol) {
    std::vector<Cell> cells = grid();
    for (int round = 0; round < 20; ++round) {
      const auto next = refinement_points(cells, tol);
      if (next.empty()) break;
      for (const auto& p : next) cells.push_back(refined_cell(p.lambda_over_L, p.Fr, f));
    }
    return cells.size() - grid().size();
  };
  const std::size_t along_Fr = refine_with({.Fr = 0.005});
  const std::size_t along_L = refine_with({.lambda_over_L = 0.03125});
  const std::size_t both = refine_with({.Fr = 0.005, .lambda_over_L = 0.03125});
  EXPECT_EQ(along_Fr, 5u * 4);  // one boundary on each of the 5 Fr lines, four bisections
  EXPECT_GT(along_L, 0u);
  EXPECT_EQ(both, along_Fr + along_L);
}

TEST(BoundaryRefinement, TheCostBeforeTheLabelsIsLinesTimesLog2StepOverTolerance) {
  sweep::SweepSpec s;
  s.variants = {"bare", "skegs"};
  s.Fr = {0.2, 0.25, 0.3, 0.35, 0.4};
  s.H_over_lambda = {0.03, 0.06};
  s.lambda_over_L = {1.0, 1.5, 2.0};
  s.heading_deg = {0, 20};
  const auto cost = refinement_cost(s, {.Fr = 0.005, .lambda_over_L = 0.1});
  ASSERT_EQ(cost.size(), 2u);
  EXPECT_EQ(cost[0].axis, LineAxis::Fr);
  EXPECT_EQ(cost[0].lines, 2u * 2 * 3 * 2);       // one line per variant, H/λ, λ/L, heading
  EXPECT_EQ(cost[0].runs_per_boundary, 4);         // 0.05 / 0.005 = 10: ceil(log2 10)
  EXPECT_EQ(cost[1].axis, LineAxis::lambda_over_L);
  EXPECT_EQ(cost[1].lines, 2u * 5 * 2 * 2);
  EXPECT_EQ(cost[1].runs_per_boundary, 3);         // 0.5 / 0.1 = 5: ceil(log2 5)
  EXPECT_EQ(refinement_text({.Fr = 0.005, .lambda_over_L = 0.1}), "Fr 0.005, lambda_over_L 0.1");
}

}  // namespace
}  // namespace broach::postproc

#pragma once
// Regime boundaries as numbers: along each line of the grid (one variant, heading, H/λ and
// λ/L, Fr varying; or, along λ/L or H/λ, the others fixed) the value at which each regime
// begins, interpolated between the two points whose labels differ.
//
// The rule (docs/maps.md): where the classifier's own criterion separating the two labels
// is a threshold on a continuous metric of the run, the boundary is where that metric,
// interpolated linearly along the line between the two points, crosses the threshold:
//
//   none ↔ marginal (surf)              peak u / c         crosses marginal_surf_fraction (0.9)
//   none|marginal ↔ surf-riding|blocking mean u / c        crosses 1 − capture_mean_tol (0.99)
//   overtaking ↔ any other surf label   mean u / c         crosses 1 + capture_mean_tol (1.01)
//   surf-riding ↔ wave-blocking         U0 = c exactly:    Fr = sqrt((λ/L) / 2π), λ/L = 2π Fr²
//                                                          (along H/λ it does not move)
//   none ↔ marginal|broach (broach)     max |ψ_dev|        crosses broach_heading_dev (20°)
//
// If the two metric values do not bracket the threshold (the label changed for another
// of its conditions, e.g. the 5 % band of a capture), or for marginal ↔ broach (the yaw
// acceleration condition has no continuous metric), the boundary is the midpoint of the two
// points. Every boundary says which rule gave it. Unlabelled points are skipped.
#include <string>
#include <vector>

#include "postproc/outcomes.hpp"

namespace broach::postproc {

enum class LabelKind { surf, broach };
const char* name(LabelKind kind);  ///< "surf", "broach"

/// The axis a line runs along.
enum class LineAxis { Fr, H_over_lambda, lambda_over_L };
const char* name(LineAxis axis);  ///< "Fr", "H_over_lambda", "lambda_over_L"
double coordinate(const Cell& cell, LineAxis axis);

/// One labelled point of a line.
struct LinePoint {
  double x = 0;  ///< its value along the line

  std::string surf, broach;
  double mean_speed_vs_celerity_pct = kNaN;
  double peak_speed_over_celerity = kNaN;
  double max_heading_dev_deg = kNaN;
};

struct BoundaryThresholds {
  double marginal_surf_fraction = 0.9;  ///< classify's default (Table 3)
  double capture_mean_tol = 0.01;
  double broach_heading_dev_deg = 20.0;  ///< Table 5
};
BoundaryThresholds boundary_thresholds(const classify::ClassifyParams& p);

struct Boundary {
  LabelKind kind = LabelKind::surf;
  std::string from, to;         ///< label below and above the boundary (along the line)
  double at = 0;                ///< where `to` begins
  double below = 0, above = 0;  ///< the points either side
  std::string rule;  ///< "peak_speed_over_celerity = 0.9", "U0 = c", "midpoint", ...
};

/// The boundaries along one line (points in any order; sorted by x here), for the surf
/// or the broach label. `celerity_x`: where on the line U0 = c (NaN: nowhere).
std::vector<Boundary> line_boundaries(LabelKind kind, std::vector<LinePoint> points,
                                      double celerity_x, const BoundaryThresholds& t = {});

/// A line of the grid and its boundaries.
struct GridLine {
  LineAxis along = LineAxis::Fr;
  /// The values held fixed; the one of `along` is NaN.
  sweep::RunPoint fixed;
  std::vector<LinePoint> points;         ///< labelled points, by x
  std::string first_surf, first_broach;  ///< the label at the lowest labelled x
  std::vector<Boundary> boundaries;      ///< surf ones, then broach ones, each by x
};
/// Every line along `along` of a classified sweep (variant, heading, Fr, H/λ, λ/L order)
/// with its boundaries.
std::vector<GridLine> grid_lines(const std::vector<Cell>& cells, const BoundaryThresholds& t = {},
                                 LineAxis along = LineAxis::Fr);

}  // namespace broach::postproc

#pragma once
// Figure 11–16-style regime maps from any classified sweep: the numbers behind each figure
// (CSV) and an index of figures (figures.json) that scripts/plot_maps.py draws. C++ decides
// every number: the labels, the boundaries, the U0 = c line, the reference curves; the
// script only draws. Layout and file formats: docs/maps.md.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "postproc/boundaries.hpp"
#include "postproc/csv_file.hpp"
#include "postproc/outcomes.hpp"
#include "solver/core/text.hpp"

namespace broach::postproc {

/// The axis a map plane varies besides Fr (drawn horizontally, Fr vertically as in the
/// paper's Figure 11, where the blocked runs lie above the U0 = c line).
enum class PlaneAxis { lambda_over_L, H_over_lambda };
const char* name(PlaneAxis axis);  ///< "lambda_over_L", "H_over_lambda"

/// One map: a variant, a heading and a fixed value of the other axis (H/λ for a
/// (Fr, λ/L) plane, λ/L for a (Fr, H/λ) plane).
struct Plane {
  std::string variant;
  double heading_deg = 0;
  PlaneAxis axis = PlaneAxis::lambda_over_L;
  double fixed = 0;
  std::vector<std::size_t> cells;           ///< indices into the cells it was cut from
  std::vector<double> x_values, Fr_values;  ///< distinct, ascending
  std::string tag() const;                  ///< "bare_heading0_lambda_at_H0.06": part of file names
  std::string fixed_text() const;           ///< "H/λ = 0.06"
};

/// The planes of a sweep: (Fr, λ/L) planes at each H/λ when the sweep has two or more λ/L
/// values (or a single H/λ), (Fr, H/λ) planes at each λ/L when it has two or more H/λ
/// values; each per variant and heading.
std::vector<Plane> map_planes(const std::vector<Cell>& cells);

/// The line U0 = c on a plane: Fr = sqrt((λ/L) / 2π) over the plane's λ/L range, or the
/// constant Fr of its fixed λ/L.
std::pair<std::vector<double>, std::vector<double>> celerity_line(const Plane& plane,
                                                                  int samples = 41);

/// A boundary drawn on a plane: one transition (from → to) joined across the plane's lines.
struct Polyline {
  std::string name;
  std::vector<double> x, Fr;
};
/// The boundaries of one kind on a plane. Each transition's points are chained across
/// neighbouring lines, a point continuing the chain nearest in Fr (within three Fr steps of
/// the grid), else starting a new chain ("none → broach (2)"). The surf-riding ↔
/// wave-blocking boundary is left out: it is the U0 = c line itself.
std::vector<Polyline> plane_boundaries(const Plane& plane, LabelKind kind,
                                       const std::vector<GridLine>& lines);

/// A line drawn for reference on the planes it belongs to: a published (e.g. digitised)
/// boundary, or an analytical surf-riding threshold of the craft (`broach maps` computes
/// those in the app layer, from the solver's 1-DOF surge model, and passes them in).
struct ReferenceCurve {
  std::string name;
  PlaneAxis axis = PlaneAxis::lambda_over_L;
  std::optional<double> fixed;  ///< the plane's fixed value; absent: every plane of that axis
  std::string map = "any";      ///< "surf", "broach" or "any"
  std::optional<std::string> variant;  ///< only this variant's planes (absent: every variant)
  std::optional<double> heading_deg;   ///< only planes at this heading (absent: every heading)
  std::string line_kind = "reference";  ///< the lines CSV's kind: "reference" or "threshold"
  std::vector<double> x, Fr;            ///< in file order
};
/// Whether the curve belongs on the plane (axis, fixed value, variant, heading).
bool curve_on_plane(const ReferenceCurve& c, const Plane& p);
/// CSV with a header naming curve,axis,fixed,x,Fr and optionally map (docs/maps.md). Every
/// problem is collected with its line number and thrown once as InputError.
std::vector<ReferenceCurve> read_reference_curves(const std::filesystem::path& file);

/// The distance between an analytical surf-riding threshold and the simulated one, on one
/// grid line of the sweep: the simulated Fr at which surf-riding (capture) begins, against
/// the threshold curve interpolated linearly at the line's λ/L or H/λ.
struct ThresholdDistance {
  sweep::RunPoint line;  ///< the grid line (GridLine::fixed: its Fr is NaN)
  std::string curve;
  double Fr_simulated = kNaN;  ///< the lowest boundary into surf-riding (from none, marginal, overtaking)
  double Fr_threshold = kNaN;  ///< the curve at this line
  double grid_step_Fr = kNaN;  ///< the Fr spacing of the bracketing grid points
  double distance() const { return Fr_threshold - Fr_simulated; }  ///< > 0: line above
};
/// For every grid line with a boundary into surf-riding and every "threshold" curve on a
/// plane through that line (a curve covering the line's value), the distance.
std::vector<ThresholdDistance> threshold_distances(const std::vector<GridLine>& lines,
                                                   const std::vector<ReferenceCurve>& curves);
/// A readable summary: per curve the number of lines, the mean and the extreme distances.
void print_threshold_distances(std::ostream& os, const std::vector<ThresholdDistance>& d);

struct MapsResult {
  nlohmann::json index;  ///< what figures.json holds
  std::vector<GridLine> lines;         ///< along Fr
  std::vector<GridLine> lines_across;  ///< along λ/L and H/λ, those with two points or more
  std::vector<ThresholdDistance> threshold_distances;  ///< also in threshold_distances.csv
  std::vector<std::filesystem::path> files;  ///< every CSV and JSON written
};

/// Writes DIR/cells.csv, DIR/boundaries.csv (along Fr), DIR/boundaries_along_<axis>.csv
/// for λ/L and H/λ where a line along them has two points or more, per plane
/// DIR/<plane>.csv, per figure DIR/<figure>_lines.csv, and DIR/figures.json (the index
/// the plotting script reads); with "threshold" curves also DIR/threshold_distances.csv.
MapsResult write_maps(const SweepOutcomes& sweep, const std::filesystem::path& dir,
                      const std::vector<ReferenceCurve>& reference = {},
                      const BoundaryThresholds& t = {});

/// The boundaries of `lines` (all along `along`) as CSV: the values held fixed, then kind,
/// from, to, the boundary, the points either side (<axis>_below, <axis>_above) and the rule.
void write_boundaries(const std::filesystem::path& file, const std::vector<GridLine>& lines, LineAxis along);

/// The boundaries that refinement along a plane's x axis found (bracket narrower than the
/// plane's x step), as (x, Fr) points of that plane.
std::vector<std::pair<double, double>> refined_points_across(const Plane& p, LabelKind kind,
                                                            const std::vector<GridLine>& across);

/// The boundaries of every line, readable: one line per grid line of the sweep.
void print_boundaries(std::ostream& os, const std::vector<GridLine>& lines);

// ---- shared with compare ----------------------------------------------------------------

/// The label a map of `kind` shows for a cell: its surf or broach label, or the run's
/// status (pending, failed) when unlabelled.
std::string regime(const Cell& c, LabelKind kind);
/// The figures.json entry common to every figure of a plane: name, kind, title, its cells
/// and lines CSV, the axes (x = the plane's axis, y = Fr), heading and output files.
nlohmann::json plane_figure(const Plane& p, const std::string& fname, const std::string& kind,
                            const std::string& title, const std::string& cells_csv);
/// Whether the plane is drawn as a surf map, a broach map or both: heading 0 gives the
/// surf map only, other headings the broach map and the surf map.
std::vector<LabelKind> map_kinds(const Plane& plane);

}  // namespace broach::postproc

#pragma once
// Boundary refinement: where along a line (Fr varying with variant, heading, H/λ and λ/L
// fixed; or along λ/L or H/λ) two neighbouring runs carry different labels (Table 3
// surf-riding or Table 5 broaching: a boundary of boundaries.hpp), the interval between
// them is bisected with a new run, round after round, until every such interval is at
// most that axis's tolerance wide. Along λ/L a boundary that runs nearly parallel to the
// Fr axis is crossed that Fr lines never bracket closely. The runs
// go into the sweep's own store as jobs of the same sweep (sweep::SweepOptions::
// extra_points), so kill and resume work as for the grid: the rounds are replayed from
// the stored labels, which are the same whatever was interrupted, so a resumed sweep ends
// with the same runs, in the same order, as one that was never stopped.
//
// Left out: the surf-riding ↔ wave-blocking boundary, which is the line U0 = c itself
// (known exactly, boundaries.hpp). Refinement needs every run of a line, so it runs
// unsharded. The labels are the classifier's with its default thresholds. A midpoint of
// one axis is a point of the lines of the others too, and refined along them in turn.
#include <cstddef>
#include <ostream>
#include <vector>

#include "postproc/boundaries.hpp"
#include "postproc/outcomes.hpp"
#include "sweep/scheduler.hpp"

namespace broach::postproc {

/// The new run points of one round: the midpoints (rounded to 12 digits, as grid values
/// are) of every interval wider than its axis's tolerance between two labelled runs of a
/// line whose labels differ, once each, unless a run (labelled or not) already sits there.
/// Ordered by variant, heading, H/λ, λ/L, Fr. Only the cells given are considered.
std::vector<sweep::RunPoint> refinement_points(const std::vector<Cell>& cells, const sweep::Refinement& tolerance);

struct RefineReport {
  sweep::SweepReport last;       ///< the last session of run_sweep (the compaction)
  std::size_t grid_runs = 0;     ///< jobs of the grid
  std::size_t refined_runs = 0;  ///< refinement runs in the store at the end
  std::size_t ran = 0;           ///< runs of this call, grid and refinement
  int rounds = 0;                ///< refinement rounds that added runs
  int stop_signal = 0;           ///< SIGINT or SIGTERM if stopped early
};

/// Runs the grid of `options`' spec, then the refinement rounds at `tolerance` (some axis
/// > 0), then compacts the store. Progress lines go to `options.log`. Throws as
/// sweep::run_sweep does, and InputError for a sharded refinement.
RefineReport refine_sweep(const sweep::SweepOptions& options, const sweep::Refinement& tolerance);

/// What a refinement along one axis costs before its labels are known: the number of lines
/// along the axis, and the runs one boundary on one line takes (bisecting the grid's
/// narrowest step down to the tolerance: ceil(log2(step / tolerance))).
struct RefineCost {
  LineAxis axis = LineAxis::Fr;
  double tolerance = 0;
  std::size_t lines = 0;
  int runs_per_boundary = 0;
};
std::vector<RefineCost> refinement_cost(const sweep::SweepSpec& spec, const sweep::Refinement& tolerance);

/// "Fr 0.005, lambda_over_L 0.05": the axes refined and their tolerances.
std::string refinement_text(const sweep::Refinement& tolerance);

}  // namespace broach::postproc

#pragma once
// Two sweeps over the same grid side by side (two hull variants: "with or without skegs or
// tube"): the boundary shift along every line, the cells whose regime changed, and
// difference maps (B − A) of the maximum heading deviation and of the mean speed.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "postproc/maps.hpp"

namespace broach::postproc {

/// Which variant of A is compared with which of B: one variant each (any names), or the
/// same variants in both (paired by name).
std::vector<std::pair<std::string, std::string>> variant_pairs(const SweepOutcomes& a,
                                                               const SweepOutcomes& b);

/// InputError (exit 2) naming what differs, unless A and B pair up variant by variant over
/// the same points (Fr, H/λ, λ/L, heading).
void check_same_grid(const SweepOutcomes& a, const SweepOutcomes& b);

struct CellPair {
  std::size_t a = 0, b = 0;  ///< indices into a.cells, b.cells
  bool surf_changed = false, broach_changed = false;
  bool changed() const { return surf_changed || broach_changed; }
};

struct BoundaryShift {
  sweep::RunPoint line;   ///< A's grid line (GridLine::fixed: variant A, Fr NaN)
  std::string variant_b;  ///< B's variant on the same line
  LabelKind kind = LabelKind::surf;
  std::string from, to;
  double Fr_a = kNaN, Fr_b = kNaN;  ///< NaN where the transition is absent
  std::string rule_a, rule_b;
  double shift() const { return Fr_b - Fr_a; }  ///< B − A; NaN if absent in one
};

struct CompareResult {
  std::vector<CellPair> pairs;  ///< every matched cell, A's order
  std::vector<BoundaryShift> shifts;
  nlohmann::json index;
  std::vector<std::filesystem::path> files;
};

/// The pairs and the boundary shifts (no files).
CompareResult compare_sweeps(const SweepOutcomes& a, const SweepOutcomes& b,
                             const BoundaryThresholds& t = {});

/// check_same_grid, compare_sweeps, and writes DIR/pairs.csv, DIR/changed_cells.csv,
/// DIR/boundary_shift.csv, per plane DIR/plane_<tag>.csv, per figure DIR/<figure>_lines.csv
/// and DIR/figures.json (for scripts/plot_maps.py).
CompareResult write_compare(const SweepOutcomes& a, const SweepOutcomes& b,
                            const std::filesystem::path& dir, const BoundaryThresholds& t = {});

void print_compare(std::ostream& os, const SweepOutcomes& a, const SweepOutcomes& b,
                   const CompareResult& r);

}  // namespace broach::postproc

#pragma once
// broach hull CASE --export-wetted FILE [--Fr F]: the mean wetted surface the panel method
// uses (docs/bem.md), at rest or at the calm-water running attitude of a Froude number,
// for another code (WAMIT, NEMOH, Capytaine) to read.
#include <optional>
#include <string>

#include "solver/case.hpp"
#include "solver/core/input_error.hpp"

namespace broach::app {

/// Adds a problem to `issues` unless `path` ends in .stl, .gdf, .dat or .vtk.
void check_wetted_export_path(const std::string& path, InputIssues& issues);

/// What was written: the frame and the reference point, for the report.
struct WettedExport {
  std::string file, attitude;  ///< "rest" or "running at Fr 0.4 (sinkage ..., trim ...)"
  std::size_t panels = 0;
  Eigen::Vector3d G_w = Eigen::Vector3d::Zero();
};

/// Writes the wetted surface of `variant` at rest (no `Fr`) or at the calm-water attitude
/// of `Fr` (the craft built with its force models, the panel-method results from
/// `bem_cache`), in the water frame (x forward, y to port, z up, z = 0 the calm water),
/// made triangle-symmetric as `broach bem CASE` uses it; the format from the extension
/// (STL binary, WAMIT GDF with ISY = 1, NEMOH with ISYM = 1, legacy VTK). Written whole or
/// not at all.
WettedExport export_wetted_surface(const Case& c, const std::string& variant, int panels_along,
                                   std::optional<double> Fr, const std::string& path, const std::string& bem_cache);

}  // namespace broach::app

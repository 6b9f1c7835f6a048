#pragma once
// Builds the immutable Craft of one case variant: lofted mesh, mass properties, the
// added mass of the Rankine panel method on the mean wetted surface at rest, and the
// force models configured from the case sections. Done once per variant and shared
// read-only by every run of a sweep.
#include <functional>
#include <span>
#include <string>

#include "solver/case.hpp"
#include "solver/craft.hpp"
#include "solver/craft_geometry.hpp"
#include "solver/force_sections.hpp"
#include "solver/forces/slender_body_hull.hpp"
#include "solver/radiation/hydro_database.hpp"

namespace broach {

/// Where the convolution radiation model (radiation.model "convolution") gets its
/// hydrodynamic database: given the hull key of the mean wetted surface at rest
/// (radiation::hull_key) and the frequencies (rad/s) and headings (rad), return a stored
/// database or call `compute` (and store what it returns). sweep::cached_hydro_database
/// has this shape: the sweep and `broach run --bem-cache` pass an HDF5 cache in.
using HydroDatabaseSource = std::function<radiation::HydroDatabase(
    const std::string& hull_key, std::span<const double> omegas_rad_s,
    std::span<const double> headings_rad, const std::function<radiation::HydroDatabase()>& compute)>;

/// Where the build gets the rest added mass (the Rankine panel method, the costliest part
/// of a build with constant radiation): given a key of everything it depends on (method
/// version, limit, density, the wetted panels and G, exactly), return a stored 6x6
/// matrix (body axes) or call `compute` (and store what it returns).
/// sweep::cached_added_mass has this shape, next to the hydrodynamic database.
using AddedMassSource =
    std::function<Matrix6d(const std::string& key, const std::function<Matrix6d()>& compute)>;

/// Where the build gets the slender-body hull's sections (a 2D panel solve per strip, the
/// costliest part of a build once the panel-method results are cached): given
/// slender_sections_key, return stored sections or call `compute` (and store what it
/// returns). sweep::cached_slender_sections has this shape.
using SlenderSectionsSource =
    std::function<SlenderBodySections(const std::string& key, const std::function<SlenderBodySections()>& compute)>;

struct BuildOptions {
  int panels_along = 0;  ///< 0: the case's resolution
  HydroDatabaseSource hydro_database{};    ///< empty: computed at every build
  AddedMassSource rest_added_mass{};       ///< empty: computed at every build
  SlenderSectionsSource slender_sections{};  ///< empty: computed at every build
  /// Threads the build may use (the two free-surface limits of the rest added mass, the
  /// frequencies of the hydrodynamic database); 0: the machine's, at most 2. The result
  /// does not depend on it.
  int threads = 0;
};

struct BuiltCraft {
  Craft craft;
  CraftGeometry geometry;
  CraftModel model;
};

BuiltCraft build_craft_model(const Case& c, const std::string& variant, const BuildOptions& opt = {});

}  // namespace broach

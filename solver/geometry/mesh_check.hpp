#pragma once
// Checks that a panel mesh can be floated: every shell closed (or open only where the
// options allow it: along the waterline, as WAMIT wetted-surface meshes are, or along
// the centre plane y = 0 of a half mesh), manifold, consistently oriented, outward
// (positive enclosed volume), free of degenerate panels and of panels cutting through
// each other (mesh_intersection.hpp). Every problem is returned,
// each naming the panel where it was found; a bad mesh is never silently accepted.
//
// A mesh may hold several shells (hull, skegs, tube): the shells are the connected
// components of triangles joined through shared edges, and each is checked for
// orientation and volume on its own. Shells may touch along edges with merged vertices
// (an STL of hull + tube): an edge used by 2k panels is accepted when its panels pair up
// round the edge into k outward shells. Limitation: coincident faces of touching shells
// must be triangulated alike, or their diagonals show as open edges.
#include <cstddef>
#include <string>
#include <vector>

#include "solver/geometry/mesh.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/core/input_error.hpp"

namespace broach {

struct MeshCheckOptions {
  /// Open edges are allowed where both ends lie on z = waterline_z_m (wetted-surface
  /// meshes). The volume of such a shell is then the one closed by the waterplane lid.
  bool allow_open_at_waterline = false;
  double waterline_z_m = 0;
  /// Open edges are allowed where both ends lie on y = 0 (half meshes).
  bool allow_open_at_centre_plane = false;
  /// Distance from those planes still counted as on them, times the bounding-box
  /// diagonal; also the tolerance of the crossing test (mesh_intersection.hpp).
  /// Range (0, 0.01].
  double plane_tolerance_rel = 1e-6;
  /// A panel whose area is below this times the median panel area is degenerate (as is
  /// one with a repeated vertex index or a non-finite coordinate). Range [0, 1).
  double degenerate_area_rel = 1e-6;
  /// At most this many issues of each kind are listed; one more line says how many were
  /// left out. Keeps a mesh with thousands of flipped panels readable.
  std::size_t max_issues_per_kind = 20;
};

/// Every problem found. `where` is "<source_name> panel <i>" with i the 0-based
/// triangle index into mesh.triangles.
std::vector<InputIssue> check_mesh(const Mesh& mesh, const MeshCheckOptions& options,
                                   const std::string& source_name);

/// As above, but `where` names the panel as it is in the file (MeshFile::describe).
std::vector<InputIssue> check_mesh(const MeshFile& file, const MeshCheckOptions& options);

/// Only the panels cutting through each other (part of check_mesh), for a mesh that may be
/// open anywhere, as the panel method's input may be.
std::vector<InputIssue> check_crossings(const MeshFile& file, const MeshCheckOptions& options = {});

/// The options a file's format implies: a GDF or a NEMOH mesh is a wetted-surface mesh,
/// so it may be open along z = 0; an STL must be closed.
MeshCheckOptions default_check_options(const MeshFile& file);

/// Throws one InputError with every issue check_mesh() finds, if there is any.
void require_valid_mesh(const Mesh& mesh, const MeshCheckOptions& options,
                        const std::string& source_name);
void require_valid_mesh(const MeshFile& file, const MeshCheckOptions& options);

/// Signed volume enclosed by the mesh, by the divergence theorem with the field chosen
/// so that a lid on z = lid_z (and, if centre_plane_open, on y = 0) adds nothing:
/// V = sum over panels of  integral of (z - lid_z) n_z dS,  or of  y n_y dS.
/// Exact for closed shells (any lid_z); positive when outward.
double signed_volume(const Mesh& mesh, double lid_z = 0, bool centre_plane_open = false);

}  // namespace broach

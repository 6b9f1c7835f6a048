#pragma once
// The frequency-domain panel method's input for a case variant: the mean wetted surface
// of the hull floating at rest (upright, free trim, the variant's displacement) in the
// water frame w of the rest pose (x forward, y to port, z up, z = 0 the calm water), and
// the centre of gravity in that frame (the reference point of the database for a case).
#include <Eigen/Core>
#include <string>

#include "solver/case.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh.hpp"

namespace broach {

/// True if every vertex of `m` has a mirror image in y = 0 within `tol` (m).
bool vertices_symmetric_in_y(const Mesh& m, double tol);

/// The part of `m` with y ≥ 0 (triangles crossing y = 0 cut there) and its mirror image
/// (y → −y, vertex order reversed so normals stay outward), tags and internal flags kept:
/// a mesh whose triangles pair exactly across y = 0, so that the panel method can use
/// port–starboard symmetry. A lofted hull has a symmetric vertex set but its quads are
/// split along diagonals that do not mirror one another (and a few triangles straddle the
/// centre plane); this re-triangulates the starboard side as the mirror of the port side,
/// an equally fine discretisation of the same surface.
Mesh port_half_mirrored(const Mesh& m);

struct CaseWettedSurface {
  Mesh wetted_w;                                  ///< mean wetted surface at rest, frame w
  Eigen::Vector3d G_w = Eigen::Vector3d::Zero();  ///< centre of gravity, frame w, m
  std::string variant;
  int panels_along = 0;     ///< the mesh resolution used
  std::string description;  ///< "case knrm-concept2, variant bare, 60 panels along"
};

/// The mean wetted surface of a built craft model floating at `rest` (its pose at rest, as
/// measure_geometry() finds it), symmetrised as below; `description` is kept.
CaseWettedSurface rest_wetted_surface(const CraftModel& m, const Equilibrium& rest,
                                      const std::string& description);

/// Lofts `variant` at the case's resolution (or `panels_along` if > 0), floats it at rest
/// and clips it at the calm water; if the hull mesh's vertices are symmetric about y = 0
/// (to 1e-9 of its size; every case hull is), it is first made triangle-symmetric by
/// port_half_mirrored(), so the wetted surface is too (upright, the rest pose keeps it).
/// Throws std::runtime_error if it does not float.
CaseWettedSurface case_wetted_surface(const Case& c, const std::string& variant,
                                      int panels_along = 0);

}  // namespace broach

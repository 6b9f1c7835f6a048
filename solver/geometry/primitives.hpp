#pragma once
// Closed, outward-oriented meshes of simple bodies with closed-form properties, for the
// tests of hydrostatics, Froude-Krylov and radiation. Coordinates: z up.
#include "solver/geometry/mesh.hpp"

namespace broach::primitives {

/// Box [x0, x0+L] x [-B/2, B/2] x [z0, z0+D], nx x ny x nz quads per side pair.
Mesh box(double L, double B, double D, double x0, double z0, int nx, int ny, int nz);
/// Sphere of radius a about c: n_theta latitude bands, n_phi longitudes (UV sphere,
/// vertices on the sphere).
Mesh sphere(double a, const Eigen::Vector3d& c, int n_theta, int n_phi);
/// Ellipsoid with semi-axes (ax, ay, az) about c, UV-parametrised like sphere().
Mesh ellipsoid(double ax, double ay, double az, const Eigen::Vector3d& c, int n_theta, int n_phi);
/// Vertical or horizontal circular cylinder: axis along `axis` (0 = x, 2 = z), radius a,
/// length h, centred on c; n_around facets, n_along divisions, flat capped ends.
Mesh cylinder(double a, double h, const Eigen::Vector3d& c, int axis, int n_around, int n_along);
/// Wigley hull y = ±(B/2)(1 - (2x/L)^2)(1 - (z/T)^2), x in [-L/2, L/2], z in [-T, 0]
/// below the waterline and closed by a flat deck at z = deck_z >= 0 (wall-sided above).
Mesh wigley(double L, double B, double T, double deck_z, int n_along, int n_depth);
/// Wetted surface (open at the waterplane z = 0, z in [-T, 0]) of Journée's (1992) Wigley
/// models, ξ = 2x/L, η = 2y/B, ζ = z/T:
///   η = (1 − ζ²)(1 − ξ²)(1 + 0.2ξ²) + α ζ²(1 − ζ⁸)(1 − ξ²)⁴,
/// α = 1 for Wigley I and II (C_m 0.909), α = 0 for III and IV (C_m 0.667).
/// n_along cells in x (uniform), n_depth in z (uniform), two triangles per cell whose
/// diagonals mirror from port to starboard, so the mesh is port–starboard symmetric.
Mesh journee_wigley_wetted(double L, double B, double T, double alpha, int n_along, int n_depth);
/// Hemisphere below z = c.z (open at the waterplane: a wetted-surface mesh).
Mesh hemisphere_wetted(double a, const Eigen::Vector3d& c, int n_theta, int n_phi);

}  // namespace broach::primitives

#pragma once
// Hydrostatics of a panel mesh cut exactly by a plane (the calm free surface), and the
// floating equilibrium and GZ curve built on it. The mesh is in the hull frame h
// (docs/solver.md); the plane is z_w = 0 of a water frame w (x_w forward, y_w to port,
// z_w up), placed by a pose. Panels are clipped at the plane, not kept or dropped by
// centroid (see wetted_surface.hpp).
#include <Eigen/Geometry>
#include <vector>

#include "solver/geometry/mesh.hpp"

namespace broach {

/// Where the hull sits relative to the calm water plane.
/// p_w = R(heel, trim) (p_h - G_h) + (0, 0, zG_w): R = Ry(-trim) Rx(heel) in the
/// y-port / z-up water frame, so heel > 0 puts the starboard side down and trim > 0
/// lifts the bow (docs/solver.md).
struct FloatingPose {
  Eigen::Vector3d G_h = Eigen::Vector3d::Zero();  ///< reference point (the CG) in hull frame, m
  double zG_w_m = 0;                               ///< height of G above the water plane, m
  double heel_rad = 0;
  double trim_rad = 0;
  Eigen::Isometry3d X_wh() const;  ///< hull -> water frame
};

struct Hydrostatics {
  double volume_m3 = 0;
  double wetted_surface_m2 = 0;           ///< wetted panels, internal faces excluded
  Eigen::Vector3d B_h = Eigen::Vector3d::Zero();  ///< centre of buoyancy, hull frame
  Eigen::Vector3d B_w = Eigen::Vector3d::Zero();  ///< centre of buoyancy, water frame
  double waterplane_area_m2 = 0;
  Eigen::Vector2d waterplane_centroid_w = Eigen::Vector2d::Zero();  ///< (x_w, y_w)
  double I_T_m4 = 0;  ///< waterplane second moment about its centroid's x_w axis
  double I_L_m4 = 0;  ///< waterplane second moment about its centroid's y_w axis
  double BM_T_m = 0;
  double BM_L_m = 0;
};

/// Repeated hydrostatics of one mesh (equilibrium iterations, GZ curves): the mesh's
/// open edges are found once and the vertex buffers are reused. Holds a reference to the
/// mesh; not shared between threads.
class HydrostaticsEvaluator {
 public:
  explicit HydrostaticsEvaluator(const Mesh& mesh_h);
  Hydrostatics evaluate(const Eigen::Isometry3d& X_wh);

 private:
  const Mesh* mesh_;
  std::vector<std::array<int, 2>> open_edges_;
  std::vector<Eigen::Vector3d> p_;
  std::vector<double> s_;
  double plane_tol_ = 0;
};

/// Hydrostatics of the part of `mesh_h` below the plane z_w = 0 of X_wh.
/// Boundary edges of an open mesh that lie in the plane (WAMIT-style wetted-surface
/// meshes) close the waterplane just as cut edges do.
Hydrostatics hydrostatics(const Mesh& mesh_h, const Eigen::Isometry3d& X_wh);

struct Equilibrium {
  FloatingPose pose;
  Hydrostatics hs;
  double GM_T_m = 0;  ///< z_B + BM_T - z_G (water frame, upright)
  double GM_L_m = 0;
  int iterations = 0;
};

/// Solves for height and trim (heel held fixed) so that rho*V = mass and B lies on the
/// vertical through G. Throws std::runtime_error if it does not converge.
Equilibrium float_at_rest(const Mesh& mesh_h, double mass_kg, const Eigen::Vector3d& G_h,
                          double rho_kg_m3, double heel_rad = 0, bool free_trim = true);

struct GZPoint {
  double heel_rad;
  double GZ_m;
  double trim_rad;
  double zG_w_m;
};
/// Righting lever at constant displacement (free trim) for each heel angle.
std::vector<GZPoint> gz_curve(const Mesh& mesh_h, double mass_kg, const Eigen::Vector3d& G_h,
                              double rho_kg_m3, const std::vector<double>& heels_rad);

/// Area under a GZ curve from its first point to the heel `to_rad` (trapezoidal over the
/// curve's points up to that heel; the curve's heels ascending), m rad.
double gz_area_m_rad(const std::vector<GZPoint>& gz, double to_rad);
/// The point of largest GZ (the first one, if several are equal); the curve must not be empty.
GZPoint gz_maximum(const std::vector<GZPoint>& gz);

// The naval architect's quantities of a floating state, in the units of their name.
/// Tonnes per centimetre of parallel sinkage: ρ A_wp × 0.01 m, in t.
double tonnes_per_cm(double rho_kg_m3, double waterplane_area_m2);
/// Moment to change trim by 1 cm: Δ GM_L / (100 Lpp), in t m per cm (Δ in t).
double moment_to_change_trim_1cm_t_m(double rho_kg_m3, double volume_m3, double GM_L_m, double Lpp_m);

}  // namespace broach

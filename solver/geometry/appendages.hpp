#pragma once
// Appendages added to the lofted hull: twin skegs aft and the fender tube along the
// gunwale. Each is its own closed, outward shell appended to the hull mesh. Where an
// appendage lies against the hull its face is flagged internal (it carries pressure,
// which cancels against the hull panels under it, but is not wetted surface), and the
// two shells never overlap in volume, so pressure integrals stay exact.
//
//   skeg: a vertical slab (constant thickness, flat sides) hanging from the hull bottom
//     at y = +-lateral_offset. Its root face lies on the bottom plane, which is exactly
//     planar where the keel is straight and the deadrise constant (HullForm::
//     planar_bottom_end_x_m), so root and hull coincide. Profile: trailing edge
//     vertical at x_te, depth `span` (measured vertically at the skeg's centre plane,
//     the tip parallel to the bottom), root chord c_r, tip chord c_t (leading edge swept).
//     Limitation: the hull panels under the root are not split, so they still count as
//     wetted surface (2 c_r t / cos(deadrise) in all, 0.47 m2 for the case).
//   tube: a circular segment of diameter D swept through the station planes from x_aft
//     to x_fwd, its chord the hull's gunwale band (the top strip of side panels, from
//     the sheer down gunwale_band_m along the topside), bulging outboard. The contact
//     face is the gunwale band's own triangles, reversed, so it coincides exactly with
//     the hull; those hull triangles are flagged internal too. Ends are flat caps in the
//     end stations' planes.
#include <Eigen/Core>
#include <string>

#include "solver/geometry/loft.hpp"
#include "solver/core/input_error.hpp"

namespace broach {

struct SkegParameters {
  double lateral_offset_m = 1.20;    ///< |y_h| of the skeg centre plane, (0, chine half-breadth)
  double trailing_edge_x_m = 0.30;   ///< x_h of the trailing edge, [0, planar bottom end)
  double root_chord_m = 3.60;        ///< (0, inf); leading edge at root within the planar bottom
  double tip_chord_m = 2.40;         ///< (0, root_chord]
  double span_m = 0.45;              ///< depth below the root, (0, inf)
  double thickness_m = 0.06;         ///< (0, 0.5)
  double mass_each_kg = 110;         ///< [0, inf); centroid = the slab's volume centroid
};

struct TubeParameters {
  double diameter_m = 0.45;   ///< D, > gunwale band chord
  double aft_end_x_m = 0.0;   ///< x_h of the aft end, snapped to the nearest station
  double fwd_end_x_m = 15.0;  ///< x_h of the forward end, snapped to the nearest station
  double mass_per_length_kg_m = 20;  ///< per metre of tube (one side), [0, inf)
};

/// Mass of one appendage as a uniform solid filling its shell.
struct MassItem {
  std::string name;
  double mass_kg = 0;
  Eigen::Vector3d centroid_h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_centroid_h = Eigen::Matrix3d::Zero();  ///< about its centroid, hull axes
  double volume_m3 = 0;
};

/// Volume, centroid and inertia (per unit density) of the solid bounded by a closed
/// outward shell: sum over tetrahedra (origin, triangle), using
/// int x x^T dV = V/20 (sum v_i v_i^T + (sum v_i)(sum v_i)^T) with v_0 = 0.
MassItem solid_properties(const Mesh& shell, double mass_kg, std::string name);

/// Checks skeg parameters against the hull form (root within the planar bottom, inside
/// the chine, tip above the baseline is not required). Issues under `path`.
void validate(const SkegParameters& s, const HullForm& form, const std::string& path,
              InputIssues& issues);
void validate(const TubeParameters& t, const HullForm& form, const std::string& path,
              InputIssues& issues);

/// Appends twin skegs (port and starboard) to `hull.mesh`; panels of about
/// `panel_length_m` along the chord and over the span. Returns the pair's mass item.
MassItem add_skegs(LoftedHull& hull, const HullForm& form, const SkegParameters& s,
                   double panel_length_m);

/// Appends the port and starboard tube, flags the gunwale band internal, returns the
/// mass item (mass = mass_per_length times the length of both tubes). `arc_panels` is
/// the number of panels around the arc.
MassItem add_tube(LoftedHull& hull, const TubeParameters& t, int arc_panels);

/// Outboard extent |y| of the tube's section at station i, and the tube's section
/// geometry helper used by add_tube.
double tube_max_half_breadth(const LoftedHull& hull, const TubeParameters& t);

}  // namespace broach

#pragma once
// Calm-water resistance: a force along -x_b that opposes the surge velocity u
// (docs/forces/resistance.md has the equations, every coefficient and its source).
//
//   R(u) = 1/2 rho u|u| S (1 + k) (C_F(Re) + dC_F) + sign(u) R_res(|u|)
//   C_F  = 0.075 / (log10 Re - 2)^2,  Re = |u| Lwl / nu          (ITTC 1957)
//
// S is the instantaneous wetted surface measured by the Froude-Krylov model in the same
// evaluation (ForceInput::shared), less the transom's rest area (a ventilated transom is
// dry and carries no friction; the Froude-Krylov area counts the transom panels); the
// rest wetted surface when no area was measured. k = 0 by default, as in the paper
// (section 4). R_res is one of
//   "holtrop"       Holtrop & Mennen (1982) with Holtrop's (1984) re-analysis: wave
//                   resistance R_W (three speed branches) plus the immersed-transom term
//                   R_TR, both from the hull's rest dimensions;
//   "savitsky"      Savitsky (1964) planing resistance of the prismatic bottom where his
//                   equations hold (C_V >= 0.6), Holtrop's below volume Froude number
//                   0.5 (displacement speeds), and a monotone cubic join between; the
//                   friction change from the rest wetted surface is added as for "table";
//   "table"         measured total resistance vs speed (monotone cubic interpolation);
//                   the friction change from the rest wetted surface to the
//                   instantaneous one is added, so that a wetter hull still drags more;
//   "friction_only" none (friction only).
// R is odd in u. Below Re = 1e5 the friction coefficient is held at C_F(1e5), so R stays
// finite and smooth (~u^2) as u -> 0.
#include <optional>
#include <string>
#include <vector>

#include "solver/case.hpp"
#include "solver/craft_geometry.hpp"
#include "solver/forces/force_model.hpp"
#include "solver/forces/savitsky_planing.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {

struct ResistanceConfig {
  /// "holtrop" | "savitsky" | "table" | "friction_only".
  std::string method = "holtrop";
  double form_factor_k = 0.0;        ///< k of 1 + k, -, [0, 1]; paper: 0
  double roughness_allowance = 0.0;  ///< dC_F added to C_F, -, [-0.001, 0.002]; default 0
  /// Holtrop's transom term R_TR (for "holtrop"); false when the Froude-Krylov model
  /// already drops the transom pressure and the lead wants no overlap (see the docs).
  bool transom_term = true;
  /// 1984 (default): Holtrop's re-analysis, low-speed branch with m4. 1982: the original
  /// low-speed branch with m2 (only to check against the 1982 worked example).
  int holtrop_edition = 1984;
  /// Subtract the rest transom area from the wetted surface used for friction.
  bool exclude_transom_area = true;
  std::vector<double> table_speed_mps;     ///< strictly increasing, >= 0
  std::vector<double> table_resistance_N;  ///< total calm-water resistance, >= 0
};

/// Reads the case section "resistance" (keys: method, form_factor_k, roughness_allowance,
/// transom_term, holtrop_edition, exclude_transom_area, table {speed_mps, resistance_N}).
/// Issues are recorded with their JSON paths; unknown keys are rejected.
ResistanceConfig parse_resistance_config(JsonReader& r);

/// ITTC 1957 model-ship correlation line, C_F = 0.075 / (log10 Re - 2)^2, Re > 100.
double ittc57_friction_coefficient(double reynolds);

/// Hull particulars Holtrop's regression uses (SI; lengths on the waterline at rest).
struct HoltropHull {
  double L_m = 0;          ///< waterline length
  double B_m = 0;          ///< waterline beam
  double T_m = 0;          ///< mean draught
  double volume_m3 = 0;    ///< displaced volume
  double CM = 0;           ///< midship section coefficient A_x / (B T)
  double CP = 0;           ///< prismatic coefficient V / (A_x L)
  double CWP = 0;          ///< waterplane coefficient A_wp / (L B)
  double lcb_percent = 0;  ///< LCB forward of L/2, % of L (negative aft)
  double A_T_m2 = 0;       ///< immersed transom area at rest
  double A_BT_m2 = 0;      ///< transverse bulb area (0: no bulb)
  double h_B_m = 0;        ///< centre of A_BT above the keel
  double T_F_m = 0;        ///< forward draught (used with a bulb only)
};

/// The rest hull of a measured craft: CM from the largest station section, CP, CWP, lcb
/// from the rest centre of buoyancy, no bulb.
HoltropHull holtrop_hull(const CraftGeometry& g);

/// Intermediate values of Holtrop's wave and transom resistance at one speed (for the
/// docs and the tests against the published example).
struct HoltropTerms {
  double Fn = 0, L_R = 0, i_E_deg = 0, c1 = 0, c2 = 1, c3 = 0, c5 = 0, c7 = 0, c15 = 0, c16 = 0,
         c17 = 0, m1 = 0, m3 = 0, m_cos = 0, lambda = 0;
  double R_W_N = 0;  ///< wave resistance
  double FnT = 0, c6 = 0;
  double R_TR_N = 0;  ///< immersed-transom pressure resistance
};

/// Holtrop & Mennen (1982) / Holtrop (1984): R_W and R_TR at speed u >= 0.
HoltropTerms holtrop_terms(const HoltropHull& h, double u_mps, double rho, double g,
                           int edition = 1984);

/// The planing bottom of a measured craft at rest: chine beam and deadrise at the transom,
/// G from the transom along the baseline and above the keel there, the weight from the
/// rest displacement; the thrust line horizontal in the hull frame at
/// `thrust_z_above_base_m` (nullopt: through G, Savitsky's short form).
PlaningHull planing_hull(const CraftGeometry& g, const Environment& env,
                         std::optional<double> thrust_z_above_base_m);

/// Savitsky's join: Holtrop up to this volume Froude number u / sqrt(g V^(1/3)).
inline constexpr double kSavitskyJoinFromFnV = 0.5;
/// ... and Savitsky from his lowest speed coefficient C_V = u / sqrt(g b).
inline constexpr double kSavitskyJoinToCv = 0.6;

class CalmWaterResistance final : public ForceModel {
 public:
  /// `thrust_z_above_base_m`: height of the thrust line (the water jets' nozzles) above
  /// the baseline, for Savitsky's moment balance (nullopt: through G).
  CalmWaterResistance(const CraftGeometry& geometry, const Environment& env, ResistanceConfig cfg,
                      std::optional<double> thrust_z_above_base_m = std::nullopt);
  std::string_view name() const override { return "resistance"; }
  Wrench evaluate(const ForceInput& in, ForceWorkspace* ws) const override;

  /// Total calm-water resistance R(u) (N), odd in u, on wetted area S (m^2) as measured
  /// by the Froude-Krylov model (S <= 0: the rest wetted surface). The force on the craft
  /// is -R(u) along x_b.
  double calm_resistance(double u_mps, double wetted_area_m2 = 0) const;
  /// Parts of R(u) for u >= 0 (N): skin friction on S (with 1 + k and dC_F; S <= 0: the
  /// rest surface), residuary (for "table" and "savitsky", R less the rest friction).
  double friction(double u_mps, double wetted_area_m2 = 0) const;
  double residuary(double u_mps) const;
  /// Least-squares polynomial R(u) ~ sum r_i u^i on [u_min, u_max] (N, u in m/s), for
  /// the 1-DOF surge model (surge/surge_model.hpp); `samples` equally spaced speeds, rest
  /// wetted area.
  std::vector<double> fit_polynomial(double u_min, double u_max, int degree,
                                     int samples = 101) const;

  /// Savitsky's planing equilibrium of the craft's bottom at speed u (whatever the
  /// method; nullopt when there is no trim root), with ITTC 1957 friction, k and dC_F.
  std::optional<PlaningAttitude> planing_attitude(double u_mps) const;

  const ResistanceConfig& config() const { return cfg_; }
  std::optional<double> thrust_z_above_base_m() const { return thrust_z_; }
  const HoltropHull& hull() const { return hull_; }
  double rest_wetted_area_m2() const { return S_rest_; }

 private:
  double friction_area(double wetted_area_m2) const;
  double holtrop_residuary(double u) const;
  double table_resistance(double u) const;
  void tabulate_savitsky();
  void set_table_slopes();

  ResistanceConfig cfg_;
  HoltropHull hull_;
  PlaningHull planing_;
  std::optional<double> thrust_z_;
  double rho_, g_, nu_, Lwl_, S_rest_, A_T_;
  // The table "table" and "savitsky" interpolate (the user's, or Savitsky's joined to
  // Holtrop's) and its Fritsch-Carlson tangents.
  std::vector<double> table_u_, table_R_, table_slope_;
};

}  // namespace broach

#pragma once
// Water-jet propulsion and steering: a semi-empirical momentum model of the craft's twin
// jets (docs/forces/waterjet.md has the equations, the coefficients and their sources).
//
// Per jet, pump setting n >= 0 (rev/s; n < 0 is taken as 0: no reversing bucket):
//   u_j = k_j n                      jet velocity at the nozzle
//   Q   = A_n u_j                    flow rate
//   u_in = u + q z_in - r y_in       surge velocity of the inlet point (body axes)
// "jet_momentum" (default): the ram drag acts at the inlet, the turned jet at the nozzle:
//   inlet:  X = -(1 - t) rho Q (1 - w) u_in
//   nozzle: X = (1 - t) rho Q u_j cos(delta),  Y = rho Q u_j sin(delta)
// so at delta = 0 the thrust is T = (1 - t) rho Q (u_j - (1 - w) u_in) and it falls as the
// inflow rises; the side force does not depend on the inflow.
// "net_thrust": the net thrust T is turned by delta at the nozzle, X = T cos(delta),
//   Y = T sin(delta), so the steering force falls with the inflow too (the effect the
//   paper, section 5.2, blames for the loss of steering moment while surf-riding).
// Moments are r x F about G. Positive delta (docs/solver.md) pushes the stern to
// starboard (Y > 0 at x_b < 0), a negative yaw moment: the bow turns to port.
// The nozzle angle is taken as given: its limits belong to the autopilot.
#include <array>
#include <string>

#include "solver/case.hpp"
#include "solver/craft_geometry.hpp"
#include "solver/control/autopilot.hpp"
#include "solver/forces/force_model.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {

struct WaterjetConfig {
  int count = 2;                        ///< 1 (on the centre plane) or 2 (at +-lateral offset)
  double nozzle_area_m2 = 0.06158;      ///< A_n, nozzle exit area per jet (D_n = 0.28 m), > 0
  double jet_velocity_per_rev_m = 1.0;  ///< k_j, u_j = k_j n, m per rev, > 0
  double wake_fraction = 0.05;          ///< w, inlet wake fraction, [0, 0.5]
  double thrust_deduction = 0.0;        ///< t, [-0.2, 0.5]
  // Positions in the hull frame (x from the AP forward, z above the baseline); the
  // transom is at the AP.
  double nozzle_x_from_AP_m = -0.50;    ///< nozzle exit, aft of the transom
  double nozzle_z_above_base_m = 0.65;  ///< nozzle centre, below the rest waterline
  double inlet_x_from_AP_m = 2.50;      ///< centre of the inlet opening, hull bottom
  double inlet_z_above_base_m = 0.60;
  double lateral_offset_m = 1.00;                 ///< |y| of each jet (count = 2), [0, inf)
  std::string side_force_model = "jet_momentum";  ///< "jet_momentum" | "net_thrust"
};

/// Reads the case section "waterjet" (keys as the fields above; issues with JSON paths;
/// unknown keys rejected).
WaterjetConfig parse_waterjet_config(JsonReader& r);

/// Thrust polynomial of the 1-DOF surge model (surge/surge_model.hpp) at delta = 0, no
/// yaw or pitch rate, both jets:
/// T(u, n) = tau0 n^2 + tau1 u n + tau2 u^2 (N; n in rev/s, u in m/s).
struct ThrustCoefficients {
  double tau0 = 0, tau1 = 0, tau2 = 0;
};

class Waterjet final : public ForceModel {
 public:
  /// `geometry` gives the body-frame origin (x_ap_b_m, KG_m); `env` the water density.
  Waterjet(const CraftGeometry& geometry, const Environment& env, WaterjetConfig cfg);
  std::string_view name() const override { return "waterjet"; }
  Wrench evaluate(const ForceInput& in, ForceWorkspace* ws) const override;

  /// The wrench of all jets for body velocities (u, v, w), rates (p, q, r), setting n
  /// (rev/s) and nozzle angle delta (rad).
  Wrench wrench(const Eigen::Vector3d& velocity_b, const Eigen::Vector3d& omega_b,
                double jet_setting, double nozzle_rad) const;
  /// Net thrust (X at delta = 0, no rates), N.
  double thrust(double u_mps, double jet_setting) const;
  ThrustCoefficients thrust_coefficients() const;
  /// The setting n >= 0 (rev/s) giving `thrust_N` (>= 0) at surge speed u: the larger root
  /// of tau0 n^2 + tau1 u n = T. std::invalid_argument for negative thrust.
  double jet_setting_for_thrust(double thrust_N, double u_mps) const;
  /// |N| (N m) at |delta| = delta_max, speed u, setting n, no drift or rates.
  double max_steering_moment(double u_mps, double jet_setting,
                             double delta_max_rad = kTable4MaxDeflectionDeg * std::numbers::pi / 180) const;

  const WaterjetConfig& config() const { return cfg_; }
  /// Body-frame positions of each jet's nozzle and inlet (count() entries).
  int count() const { return cfg_.count; }
  const Eigen::Vector3d& nozzle_b(int i) const { return nozzle_b_[i]; }
  const Eigen::Vector3d& inlet_b(int i) const { return inlet_b_[i]; }

 private:
  WaterjetConfig cfg_;
  double rho_;
  bool net_thrust_model_;
  std::array<Eigen::Vector3d, 2> nozzle_b_, inlet_b_;
};

}  // namespace broach

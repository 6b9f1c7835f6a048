#pragma once
// The quasi-steady analysis of the paper's section 5.2 (Figures 17 and 18;
// docs/quasi-steady.md): the craft held at a fixed position xi in the wave while
// travelling with it, free to heave, pitch and roll until settled.
//
// Held: heading chi (psi = chi), no drift, no rates; the velocity component along the
// wave direction equals the celerity c, so the speed along x_b is U = c / cos(chi) (paper:
// "the component of the forward speed in the wave direction needs to stay equal to the
// wave celerity"); G at x_e = xi, y_e = 0, the wave frozen at t = 0 (crest at x_e = 0):
// the craft and the wave move together, so the problem is steady in the craft's frame.
// broach's xi/lambda is the position of G ahead of a crest (docs/solver.md).
//
// Two settled solutions per xi (solve_equilibrium, free heave, pitch, roll), as the paper:
//   jet off:              the wave force and moment;
//   jet on, |delta| = 23: the calm-water setting n of Fr, the nozzle deflected against
//                         the wave moment: the steering moment.
// and one calm-water solution at U, jet off (the reference). With X and N the body-frame
// surge force and yaw moment of everything but the jet (gravity included):
//   X_wave(xi)  = X_off,wave(xi) - X_off,calm(U)           wave's longitudinal force, N
//   Delta X     = T(U; n) - R(U),  R(U) = -X_off,calm(U)   thrust minus calm resistance at U
//   N_wave(xi)  = N_off,wave(xi) - N_off,calm(U)           wave yaw moment, N m (+: bow to stbd)
//   N_steer(xi) = the jet's yaw moment at |delta| = delta_max against N_wave, N m
// Longitudinal equilibrium: X_wave(xi) + Delta X = 0, i.e. X_wave = -Delta X (Figure 17);
// stable where dX_wave/dxi < 0 (a step forward loses push). Steering holds there when
// |N_steer| >= |N_wave| (Figure 18 plots N_wave and -N_steer).
#include <limits>
#include <vector>

#include "solver/craft_builder.hpp"

namespace broach {

struct QuasiSteadyRequest {
  double Fr = 0.46;             ///< calm-water Froude number (the jet setting), > 0
  double H_over_lambda = 0.06;  ///< > 0
  double lambda_over_L = 1.60;  ///< > 0
  std::vector<double> headings_rad;  ///< chi, |chi| < 90 deg
  int points = 36;              ///< xi/lambda = i / points
  /// The nozzle angle of the steering moment; NaN: the craft's autopilot limit (the case's
  /// autopilot.max_deflection_deg, Table 4: 23°).
  double delta_max_rad = std::numeric_limits<double>::quiet_NaN();
};

struct QuasiSteadyPoint {
  double xi_over_lambda = 0;
  double X_wave_N = 0, minus_dX_N = 0;
  double N_wave_Nm = 0, minus_N_steer_Nm = 0;
  double z_G_e_m = 0, pitch_rad = 0, roll_rad = 0;  ///< settled attitude, jet off
  bool converged = false;                            ///< both solves converged
};

struct QuasiSteadyEquilibrium {
  double xi_over_lambda = 0;
  bool stable = false;
  double N_wave_Nm = 0, N_steer_Nm = 0;  ///< |N_steer| at delta_max, interpolated
  bool steering_holds = false;
};

struct QuasiSteadyHeading {
  double heading_rad = 0;
  double speed_mps = 0;       ///< U = c / cos(chi)
  double thrust_N = 0, resistance_N = 0;
  std::vector<QuasiSteadyPoint> points;
  std::vector<QuasiSteadyEquilibrium> equilibria;  ///< every crossing X_wave = -Delta X
  /// The stable one (the first stable crossing), if any.
  const QuasiSteadyEquilibrium* stable() const;
};

struct QuasiSteadyResult {
  double Fr = 0, calm_speed_mps = 0, jet_setting = 0, celerity_mps = 0;
  double wave_length_m = 0, wave_height_m = 0;
  double delta_max_rad = 0;  ///< the nozzle angle of the steering moment
  std::vector<QuasiSteadyHeading> headings;
};

QuasiSteadyResult quasi_steady(const BuiltCraft& b, const QuasiSteadyRequest& req);

}  // namespace broach

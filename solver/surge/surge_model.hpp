#pragma once
// The 1-DOF surge model and its surf-riding thresholds in the control setting n
// (docs/surf-threshold.md):
//
//   (m + m_x) du/dt = T(u; n) - R(u) - f sin(k xi),   dxi/dt = u - c,   c = sqrt(g / k),
//   T(u; n) = tau0 n^2 + tau1 u n + tau2 u^2,          R(u) = sum_i r_i u^i,
//
// xi is the position of G ahead of a wave trough: xi = xi_broach - lambda/2 + phase/k,
// where xi_broach is broach's position of G ahead of a crest (docs/solver.md) and the
// craft's surge wave force is X(xi_broach) = f sin(k xi_broach + phase) (phase = 0 for a
// fore-and-aft symmetric body; craft_surge.hpp measures it). So the stable surf-riding
// point lies on the front face, between the quarter-wave point and the trough.
//
// Each threshold is a setting n and the Froude number Fr = U / sqrt(g L) of the calm-water
// speed U at that setting (T(U; n) = R(U)):
//   saddle-node:  T(c; n) - R(c) = -f  (surf-riding equilibria exist above it);
//   heteroclinic: the saddle's unstable manifold reaches the next saddle (surf-riding
//                 from any start above it: the surging orbit is gone);
//   melnikov:     the mean of T - R over the undamped separatrix u = c - 2A cos(k xi/2),
//                 A = sqrt(f / (k (m + m_x))), vanishes (Maki et al. 2010): a quadratic in n
//                 whose coefficients are the orbit averages <(u - c)^j> = (-2A)^j W_j.
#include <string>
#include <vector>

#include "solver/core/input_error.hpp"
#include "solver/surge/surge_dynamics.hpp"

namespace broach::surge {

struct SurgeModel {
  double mass_kg = 0;                   ///< m, > 0
  double added_mass_kg = 0;             ///< m_x, >= 0
  double length_m = 0;                  ///< L of the Froude number, > 0
  std::vector<double> resistance_coeffs;  ///< r_i of R(u) = sum r_i u^i, N (u in m/s)
  double tau0 = 0, tau1 = 0, tau2 = 0;  ///< T = tau0 n^2 + tau1 u n + tau2 u^2, N; tau0 > 0
  double wave_force_amplitude_N = 0;    ///< f, > 0
  double wavelength_m = 0;              ///< lambda, > 0
  double g_m_s2 = 9.81;                 ///< > 0
  double wave_force_phase_rad = 0;      ///< phase of X(xi_broach) (not a --surge-model key)

  double M() const { return mass_kg + added_mass_kg; }
  double k() const;
  double celerity() const;  ///< sqrt(g / k), m/s
  double thrust(double u, double n) const { return tau0 * n * n + tau1 * u * n + tau2 * u * u; }
  double resistance(double u) const;
  double net_force(double u, double n) const { return thrust(u, n) - resistance(u); }
  double froude(double u) const;
  /// The planar system at setting n (v = u - c).
  PlanarSurge planar(double n) const;
  /// broach's xi/lambda (ahead of a crest, [0, 1)) of a model xi (ahead of a trough).
  double broach_xi_over_lambda(double xi_model_m) const;
};

/// Every problem of the model, each under `where` + the JSON key (e.g. "model.json/mass_kg").
void check(const SurgeModel& m, const std::string& where, InputIssues& issues);

/// Reads `--surge-model FILE.json` (keys: docs/surf-threshold.md, "Inputs"; unknown keys
/// rejected). Throws InputError with every problem found, including check().
SurgeModel read_surge_model(const std::string& path);

/// Calm-water speed at setting n: the root of T(u; n) = R(u) in (0, 20 c]; NaN if none.
double calm_speed(const SurgeModel& m, double n);

struct ThresholdPoint {
  double n = 0;   ///< setting
  double Fr = 0;  ///< Froude number of the calm-water speed at n (saddle-node: NaN if none)
  double xi_over_lambda_stable = 0;  ///< broach xi/lambda of the stable surf-riding point at n
};

struct ThresholdOptions {
  double n_rel_tol = 1e-10;  ///< heteroclinic bracket width / n_c
  ShootOptions shoot;
};

struct SurgeThresholds {
  ThresholdPoint saddle_node, heteroclinic, melnikov;
  double celerity_mps = 0, Fr_celerity = 0;
  double n_celerity = 0;        ///< setting whose calm-water speed is c (T(c) = R(c))
  /// The wave alone holds the craft at c with the jet stopped (f >= R(c) - tau2 c^2):
  /// equilibria exist at every setting, saddle_node is reported as n = 0, Fr = 0.
  bool saddle_node_at_zero = false;
  double heteroclinic_bracket = 0;  ///< final bracket width in n
  int heteroclinic_evaluations = 0;
};

/// The three thresholds. Throws InputError (exit 2) when the model is bad or has no
/// surf-riding equilibria in range (no positive setting reaches them, the wave alone holds
/// the craft at c with the jet stopped, or no calm-water speed exists at a threshold).
SurgeThresholds surge_thresholds(const SurgeModel& m, const ThresholdOptions& opt = {});

}  // namespace broach::surge

#pragma once
// What the classifier needs to know about a run besides its trace, and every threshold of
// Tables 3 and 5. Defaults are the paper's where the paper gives a number (0.9 c, 20°, 23°);
// the tolerances the paper leaves open are broach's choices, documented in docs/classify.md.
// SI inside; degrees only at the edges (CSV columns, CLI options, JSON).
#include <optional>
#include <vector>

#include "classify/trace.hpp"

namespace broach::classify {

struct ClassifyParams {
  // --- the run -----------------------------------------------------------------------
  double celerity_mps = 0.0;    ///< wave celerity c, m/s; > 0; required
  double calm_speed_mps = 0.0;  ///< calm-water speed U0 at the run's thrust, m/s; > 0; required
  double heading_setpoint_rad = 0.0;         ///< autopilot setpoint χ_set, rad; in [−π, π]
  double nozzle_max_rad = deg_to_rad(23.0);  ///< δmax, rad; in (0, π/2]; Table 4: 23°
  /// λ, m; > 0. Only used to count wave encounters from the speed when ξ/λ is absent.
  std::optional<double> wavelength_m;

  // --- the settled part (Table 3 is judged there) --------------------------------------
  /// Fraction of the run, counted back from its last sample, that is the settled part;
  /// in (0, 1]. 0.3 = the last 30 s of the paper's 100 s runs, long after the ramp.
  double settled_fraction = 0.3;
  /// If set, the settled part is instead every sample at or after this time, s.
  std::optional<double> settled_start_s;

  // --- surf-riding, Table 3 --------------------------------------------------------------
  double marginal_surf_fraction = 0.9;  ///< marginal if the peak speed ≥ this · c; in (0, 1)
  /// Captured needs |ū − c| ≤ this · c over the settled part; in [0, 0.5). 1 % of c.
  double capture_mean_tol = 0.01;
  /// ... and every sample of the settled part within this · c of c ("the forward speed
  /// remains constant"); in [0, 1). 5 % of c.
  double capture_band = 0.05;
  /// ... and, when ξ/λ is in the trace, max − min of the unwrapped ξ/λ over the settled
  /// part ≤ this ("its longitudinal position in the wave remains constant"); wavelengths,
  /// in [0, 0.5).
  double xi_constancy_tol = 0.02;

  // --- broaching, Table 5 ----------------------------------------------------------------
  double broach_heading_dev_rad = deg_to_rad(20.0);  ///< |ψ_dev| ≥ this; in (0, π)
  /// The nozzle is "at its maximum" when it counteracts the deviation with |δ| ≥ δmax − this;
  /// rad; in [0, δmax). 0.5°: a solver's clamp gives δmax exactly, a measured nozzle rarely does.
  double nozzle_at_max_tol_rad = deg_to_rad(0.5);
  /// The yaw rate increases the deviation when sign(ψ_dev)·r > this; rad/s; ≥ 0 (Table 5: r > 0).
  double yaw_rate_min_radps = 0.0;
  /// The yaw acceleration increases it when sign(ψ_dev)·ṙ > this; rad/s²; ≥ 0 (Table 5: ṙ > 0).
  double yaw_accel_min_radps2 = 0.0;
  /// ṙ is read at the onset as the mean over the centred window [t_on − w/2, t_on + w/2]
  /// (clipped at the ends of the trace) of this width w, s; finite, ≥ 0; 0 means the onset
  /// sample's own central difference. 1 s: several samples of any solver or measured trace,
  /// short against the few seconds a broach takes to develop, and long enough to average out
  /// the "small fluctuations around zero near the time of broaching" the paper reports.
  double onset_yaw_accel_window_s = 1.0;
};

/// Every parameter out of its range, each named by its field ("celerity_mps"). Empty if valid.
std::vector<InputIssue> check_params(const ClassifyParams& params);

}  // namespace broach::classify

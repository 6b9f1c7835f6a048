#pragma once
// A trace: the time series classify reads, from a simulated run or a measured free-running
// test. classify knows nothing of the solver; the app fills a Trace from the sweep store
// or from a CSV file (classify/csv_trace.hpp). SI inside (s, m/s, rad, rad/s); frames and
// signs as docs/solver.md.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/core/input_error.hpp"

namespace broach::classify {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double deg_to_rad(double deg) { return deg / kDegPerRad; }
inline constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

/// Columns of equal length, one entry per sample, samples in strictly increasing time.
struct Trace {
  std::vector<double> t_s;             ///< time, s; strictly increasing; at least 3 samples
  std::vector<double> u_wave_mps;      ///< speed of G along the wave direction x_e, m/s
  std::vector<double> heading_rad;     ///< heading χ from x_e to x_b, positive to starboard, rad
  std::vector<double> yaw_rate_radps;  ///< r = dψ/dt, positive bow to starboard, rad/s
  std::vector<double> nozzle_rad;      ///< δ, positive turns the bow to port (docs/solver.md), rad
  /// ξ/λ: longitudinal position of G in the wave, in wavelengths, nominally in [0, 1) and
  /// wrapping when a crest passes G. Empty when unknown (measured traces): capture is then
  /// judged from the speed alone. The classifier only uses differences of ξ/λ, so its origin
  /// (crest or trough) and direction do not matter.
  std::vector<double> xi_over_lambda;
  /// How the run ended, passed through to the outcome unchanged ("completed", "capsized",
  /// "diverged", or whatever the producer uses). Labels are computed over the samples
  /// present whatever the status; judging an early end is the caller's business.
  std::string status = "completed";

  std::size_t size() const { return t_s.size(); }
  bool has_xi() const { return !xi_over_lambda.empty(); }
};

// Problems of a trace, its parameters or its file are InputIssues ("trace.csv line 7",
// "trace sample 12", or a parameter name), thrown together as one InputError (exit 2).

/// Every structural problem of a trace: column lengths, fewer than 3 samples, non-finite
/// values, non-increasing time. Empty when the trace can be classified.
std::vector<InputIssue> check_trace(const Trace& trace);

/// Angle wrapped to (−π, π].
double wrap_angle(double angle_rad);

/// Heading deviation ψ_dev = χ − χ_set wrapped to (−π, π] (docs/solver.md), per sample.
std::vector<double> heading_deviation(const Trace& trace, double heading_setpoint_rad);

/// ξ/λ made continuous: each step is taken as the shortest one modulo a wavelength, so a
/// crest passage (0.98 → 0.02) is +0.04, not −0.96. Correct as long as G moves less than
/// half a wavelength relative to the wave between two samples.
std::vector<double> unwrap_cycles(const std::vector<double>& xi_over_lambda);

}  // namespace broach::classify

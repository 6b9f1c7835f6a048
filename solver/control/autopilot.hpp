#pragma once
// Course-keeping autopilot of the paper (section 5.2, equation 1, Table 4):
//
//   delta_cmd = b * psi_dot + c * psi_dev
//
// psi_dev the deviation from the desired heading, psi_dot its rate (the yaw rate in the
// earth frame), b = 9.49 deg/(deg/s) = 9.49 s, c = 3.00 deg/deg. The nozzle follows the
// command at no more than |delta_dot| <= 10 deg/s and never beyond |delta| <= 23 deg. With
// the sign convention of docs/solver.md (positive delta turns the bow to port), a nozzle
// angle of the same sign as the deviation counteracts it.
//
// The autopilot is sampled once per time step and the nozzle held over the step
// (zero-order hold), like a digital controller; the rate limit is applied per step.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace broach {

/// Table 4's nozzle limit, deg: the default of the case's autopilot.max_deflection_deg.
inline constexpr double kTable4MaxDeflectionDeg = 23.0;

struct AutopilotConfig {
  bool enabled = true;
  double b_s = 9.49;                                      ///< damping gain, s (deg per deg/s)
  double c = 3.00;                                        ///< proportional gain, deg/deg
  double max_deflection_rad = kTable4MaxDeflectionDeg * std::numbers::pi / 180;
  double max_rate_rad_s = 10.0 * std::numbers::pi / 180;
};

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  const double two_pi = 2 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a <= 0) a += two_pi;
  return a - std::numbers::pi;
}

class Autopilot {
 public:
  explicit Autopilot(AutopilotConfig cfg) : cfg_(cfg) {}
  /// The nozzle angle for the next step of length dt, from the current one.
  double next_nozzle(double nozzle_rad, double psi_dev_rad, double psi_dot_rad_s, double dt) const {
    if (!cfg_.enabled) return 0.0;
    double cmd = cfg_.b_s * psi_dot_rad_s + cfg_.c * psi_dev_rad;
    cmd = std::clamp(cmd, -cfg_.max_deflection_rad, cfg_.max_deflection_rad);
    const double max_step = cfg_.max_rate_rad_s * dt;
    const double next = nozzle_rad + std::clamp(cmd - nozzle_rad, -max_step, max_step);
    return std::clamp(next, -cfg_.max_deflection_rad, cfg_.max_deflection_rad);
  }
  const AutopilotConfig& config() const { return cfg_; }

 private:
  AutopilotConfig cfg_;
};

}  // namespace broach

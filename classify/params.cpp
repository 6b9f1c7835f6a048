#include "classify/params.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "solver/core/text.hpp"

namespace broach::classify {
namespace {

// Adds an issue unless v lies in the range from lo to hi, each end open or closed as told.
void in_range(std::vector<InputIssue>& issues, const char* name, double v, double lo, bool lo_open,
              double hi, bool hi_open, const std::string& unit) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (ok) return;
  std::string message = "is ";
  message += short_text(v);
  message += ", expected a value in ";
  message += lo_open ? '(' : '[';
  message += short_text(lo);
  message += ", ";
  message += std::isinf(hi) ? std::string("∞") : short_text(hi);
  message += hi_open ? ')' : ']';
  message += unit;
  issues.push_back({name, std::move(message)});
}
}  // namespace

std::vector<InputIssue> check_params(const ClassifyParams& p) {
  std::vector<InputIssue> issues;
  const double inf = INFINITY;
  in_range(issues, "celerity_mps", p.celerity_mps, 0.0, true, inf, true, " m/s");
  in_range(issues, "calm_speed_mps", p.calm_speed_mps, 0.0, true, inf, true, " m/s");
  in_range(issues, "heading_setpoint_rad", p.heading_setpoint_rad, -kPi, false, kPi, false, " rad");
  in_range(issues, "nozzle_max_rad", p.nozzle_max_rad, 0.0, true, kPi / 2, false, " rad");
  if (p.wavelength_m) {
    in_range(issues, "wavelength_m", *p.wavelength_m, 0.0, true, inf, true, " m");
  }
  in_range(issues, "settled_fraction", p.settled_fraction, 0.0, true, 1.0, false, "");
  if (p.settled_start_s && !std::isfinite(*p.settled_start_s)) {
    issues.push_back({"settled_start_s", "is not a finite time"});
  }
  in_range(issues, "marginal_surf_fraction", p.marginal_surf_fraction, 0.0, true, 1.0, true, "");
  in_range(issues, "capture_mean_tol", p.capture_mean_tol, 0.0, false, 0.5, true,
           " (fraction of c)");
  in_range(issues, "capture_band", p.capture_band, 0.0, false, 1.0, true, " (fraction of c)");
  in_range(issues, "xi_constancy_tol", p.xi_constancy_tol, 0.0, false, 0.5, true, " wavelengths");
  in_range(issues, "broach_heading_dev_rad", p.broach_heading_dev_rad, 0.0, true, kPi, true,
           " rad");
  if (std::isfinite(p.nozzle_max_rad) && p.nozzle_max_rad > 0) {
    in_range(issues, "nozzle_at_max_tol_rad", p.nozzle_at_max_tol_rad, 0.0, false, p.nozzle_max_rad,
             true, " rad (below nozzle_max_rad)");
  }
  in_range(issues, "yaw_rate_min_radps", p.yaw_rate_min_radps, 0.0, false, inf, true, " rad/s");
  in_range(issues, "yaw_accel_min_radps2", p.yaw_accel_min_radps2, 0.0, false, inf, true,
           " rad/s²");
  in_range(issues, "onset_yaw_accel_window_s", p.onset_yaw_accel_window_s, 0.0, false, inf, true,
           " s");
  return issues;
}

}  // namespace broach::classify

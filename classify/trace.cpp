#include "classify/trace.hpp"

#include <cmath>

namespace broach::classify {
std::vector<InputIssue> check_trace(const Trace& trace) {
  std::vector<InputIssue> issues;
  const std::size_t n = trace.t_s.size();
  if (n < 3) {
    issues.push_back({"trace", std::to_string(n) +
                                   " samples; at least 3 are needed (the yaw acceleration "
                                   "uses central differences)"});
  }
  struct Column {
    const char* name;
    const std::vector<double>* values;
  };
  const Column columns[] = {{"t_s", &trace.t_s},
                            {"u_wave_mps", &trace.u_wave_mps},
                            {"heading_rad", &trace.heading_rad},
                            {"yaw_rate_radps", &trace.yaw_rate_radps},
                            {"nozzle_rad", &trace.nozzle_rad},
                            {"xi_over_lambda", &trace.xi_over_lambda}};
  bool lengths_ok = true;
  for (const auto& c : columns) {
    const bool optional_absent = c.values == &trace.xi_over_lambda && c.values->empty();
    if (!optional_absent && c.values->size() != n) {
      issues.push_back({std::string("trace column ") + c.name,
                        std::to_string(c.values->size()) + " values, expected " +
                            std::to_string(n) + " (one per time sample)"});
      lengths_ok = false;
    }
  }
  if (!lengths_ok) return issues;
  for (const auto& c : columns) {
    for (std::size_t i = 0; i < c.values->size(); ++i) {
      if (!std::isfinite((*c.values)[i])) {
        issues.push_back(
            {"trace sample " + std::to_string(i), std::string(c.name) + " is not a finite number"});
      }
    }
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(trace.t_s[i] > trace.t_s[i - 1])) {
      issues.push_back({"trace sample " + std::to_string(i),
                        "t_s = " + std::to_string(trace.t_s[i]) + " is not greater than " +
                            std::to_string(trace.t_s[i - 1]) + " (time must increase)"});
    }
  }
  return issues;
}

double wrap_angle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);  // in [−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

std::vector<double> heading_deviation(const Trace& trace, double heading_setpoint_rad) {
  std::vector<double> dev(trace.heading_rad.size());
  for (std::size_t i = 0; i < dev.size(); ++i) {
    dev[i] = wrap_angle(trace.heading_rad[i] - heading_setpoint_rad);
  }
  return dev;
}

std::vector<double> unwrap_cycles(const std::vector<double>& xi_over_lambda) {
  std::vector<double> x(xi_over_lambda.size());
  if (x.empty()) return x;
  x[0] = xi_over_lambda[0];
  for (std::size_t i = 1; i < x.size(); ++i) {
    double d = xi_over_lambda[i] - xi_over_lambda[i - 1];
    d -= std::round(d);  // shortest step modulo one wavelength
    x[i] = x[i - 1] + d;
  }
  return x;
}

}  // namespace broach::classify

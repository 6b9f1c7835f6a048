#include "solver/forces/radiation_damping.hpp"

#include <cmath>

#include "solver/core/json_reader.hpp"

namespace broach {

RadiationDampingConfig parse_radiation_damping_config(JsonReader& r) {
  RadiationDampingConfig c;
  const Range fraction{0, 2};
  c.heave_fraction = r.number_or("heave_fraction_of_critical", c.heave_fraction, fraction);
  c.roll_fraction = r.number_or("roll_fraction_of_critical", c.roll_fraction, fraction);
  c.pitch_fraction = r.number_or("pitch_fraction_of_critical", c.pitch_fraction, fraction);
  r.reject_unknown();
  return c;
}

RadiationDamping::RadiationDamping(const RadiationDampingConfig& cfg,
                                   const Eigen::Vector3d& stiffness,
                                   const Eigen::Vector3d& mass_diag) {
  const Eigen::Vector3d zeta(cfg.heave_fraction, cfg.roll_fraction, cfg.pitch_fraction);
  for (int i = 0; i < 3; ++i)
    b_(i) = 2 * zeta(i) * std::sqrt(std::max(stiffness(i), 0.0) * std::max(mass_diag(i), 0.0));
}

Wrench RadiationDamping::evaluate(const ForceInput& in, ForceWorkspace*) const {
  Wrench w;
  w.force_b.z() = -b_(0) * in.state->velocity_b.z();
  w.moment_b.x() = -b_(1) * in.state->omega_b.x();
  w.moment_b.y() = -b_(2) * in.state->omega_b.y();
  return w;
}

}  // namespace broach

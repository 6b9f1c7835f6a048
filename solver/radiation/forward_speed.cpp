#include "solver/radiation/forward_speed.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace broach::radiation {
namespace {
constexpr int kHeave = 2, kPitch = 4;  // 0-based mode indices of the 6x6 results
}  // namespace

double encounter_frequency(double omega, double speed, double heading_rad, double g) {
  return omega - omega * omega / g * speed * std::cos(heading_rad);
}

double head_seas_wave_frequency(double omega_e, double speed, double g) {
  if (speed == 0.0) return omega_e;
  const double a = speed / g;
  return (std::sqrt(1.0 + 4.0 * a * omega_e) - 1.0) / (2.0 * a);
}

HeavePitchCoefficients heave_pitch_block(const FrequencyResult& r) {
  HeavePitchCoefficients c;
  const int idx[2] = {kHeave, kPitch};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      c.added_mass(i, j) = r.added_mass(idx[i], idx[j]);
      c.damping(i, j) = r.damping(idx[i], idx[j]);
    }
  return c;
}

HeavePitchCoefficients stf_forward_speed(const HeavePitchCoefficients& zero, double omega_e,
                                         double speed) {
  if (!(omega_e > 0.0)) throw std::invalid_argument("stf_forward_speed: omega_e must be > 0");
  const double U = speed, w2 = omega_e * omega_e;
  const double a33 = zero.added_mass(0, 0), b33 = zero.damping(0, 0);
  HeavePitchCoefficients c = zero;
  c.added_mass(0, 1) -= U / w2 * b33;  // A35
  c.added_mass(1, 0) += U / w2 * b33;  // A53
  c.added_mass(1, 1) += U * U / w2 * a33;
  c.damping(0, 1) += U * a33;  // B35
  c.damping(1, 0) -= U * a33;  // B53
  c.damping(1, 1) += U * U / w2 * b33;
  return c;
}

HeavePitchBody floating_heave_pitch_body(double volume_m3, double waterplane_area_m2,
                                         double waterplane_I_L_m4, double x_F, double z_B,
                                         const Eigen::Vector3d& G, double k_yy_m, double rho,
                                         double g) {
  HeavePitchBody b;
  b.mass_kg = rho * volume_m3;
  b.I55_kg_m2 = b.mass_kg * k_yy_m * k_yy_m;
  const double dx = x_F - G.x();
  b.restoring(0, 0) = rho * g * waterplane_area_m2;
  b.restoring(0, 1) = b.restoring(1, 0) = -rho * g * waterplane_area_m2 * dx;
  b.restoring(1, 1) =
      rho * g * (waterplane_I_L_m4 + waterplane_area_m2 * dx * dx + volume_m3 * (z_B - G.z()));
  return b;
}

HeavePitchResponse heave_pitch_response(const FrequencyResult& at_wave, std::size_t heading_index,
                                        const FrequencyResult& at_encounter, double speed,
                                        const HeavePitchBody& body,
                                        const SpeedCorrectionOptions& options) {
  if (heading_index >= at_wave.heading_rad.size())
    throw std::invalid_argument("heave_pitch_response: heading index out of range");
  const double beta = at_wave.heading_rad[heading_index];
  const double g = at_wave.omega * at_wave.omega / at_wave.wave_number;
  HeavePitchResponse r;
  r.omega = at_wave.omega;
  r.omega_e = encounter_frequency(r.omega, speed, beta, g);
  if (!(r.omega_e > 0.0)) {
    std::ostringstream m;
    m << "heave_pitch_response: encounter frequency " << r.omega_e << " rad/s is not positive";
    throw std::invalid_argument(m.str());
  }
  if (std::abs(at_encounter.omega - r.omega_e) > 1e-9 * r.omega_e) {
    std::ostringstream m;
    m << "heave_pitch_response: radiation solved at " << at_encounter.omega
      << " rad/s, expected the encounter frequency " << r.omega_e;
    throw std::invalid_argument(m.str());
  }
  r.coefficients = stf_forward_speed(heave_pitch_block(at_encounter), r.omega_e, speed);

  const Vector6cd& fk = at_wave.froude_krylov[heading_index];
  const Vector6cd& dif = at_wave.diffraction[heading_index];
  r.excitation << fk(kHeave) + dif(kHeave), fk(kPitch) + dif(kPitch);
  if (options.diffraction_pitch_term) {
    const std::complex<double> i_we(0.0, r.omega_e);
    r.excitation(1) -= speed / i_we * dif(kHeave);
  }

  const double we = r.omega_e;
  Eigen::Matrix2d M;
  M << body.mass_kg, 0.0, 0.0, body.I55_kg_m2;
  const Matrix2cd Z = (-we * we * (M + r.coefficients.added_mass)).cast<std::complex<double>>() +
                      std::complex<double>(0.0, we) * r.coefficients.damping +
                      body.restoring.cast<std::complex<double>>();
  r.motion = Z.partialPivLu().solve(r.excitation);
  return r;
}

HeavePitchResponse heave_pitch_response(const BemBody& bem, double omega, double heading_rad,
                                        double speed, const HeavePitchBody& body,
                                        const SpeedCorrectionOptions& options) {
  const double beta[1] = {heading_rad};
  const FrequencyResult at_wave = bem.solve(omega, beta);
  const double we = encounter_frequency(omega, speed, heading_rad, bem.options().g);
  if (!(we > 0.0)) {
    std::ostringstream m;
    m << "heave_pitch_response: encounter frequency " << we << " rad/s is not positive";
    throw std::invalid_argument(m.str());
  }
  if (std::abs(we - omega) <= 1e-12 * omega)
    return heave_pitch_response(at_wave, 0, at_wave, speed, body, options);
  return heave_pitch_response(at_wave, 0, bem.solve(we), speed, body, options);
}

}  // namespace broach::radiation

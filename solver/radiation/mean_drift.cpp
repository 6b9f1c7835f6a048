#include "solver/radiation/mean_drift.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace broach::radiation {

using cd = std::complex<double>;

MeanDrift far_field_mean_drift(const BemBody& body, const FrequencyResult& r,
                               std::size_t heading_index, const Vector6cd& motion,
                               int n_theta) {
  const std::size_t nh = r.heading_rad.size();
  if (r.source_strength.cols() != static_cast<Eigen::Index>(6 + nh) ||
      r.source_strength.rows() != static_cast<Eigen::Index>(body.panels().size()))
    throw std::invalid_argument(
        "far_field_mean_drift: the frequency result has no source strengths of this body "
        "(solve with keep_source_strengths)");
  if (heading_index >= nh)
    throw std::invalid_argument("far_field_mean_drift: heading index " +
                                std::to_string(heading_index) + " out of " + std::to_string(nh));
  if (n_theta < 16)
    throw std::invalid_argument("far_field_mean_drift: n_theta must be >= 16, got " +
                                std::to_string(n_theta));
  const double w = r.omega, K = r.wave_number, g = body.options().g, rho = body.options().rho;
  const double beta = r.heading_rad[heading_index];
  constexpr double pi = std::numbers::pi;

  Eigen::VectorXcd sigma = r.source_strength.col(static_cast<Eigen::Index>(6 + heading_index));
  for (int j = 0; j < 6; ++j) sigma += cd(0.0, w) * motion(j) * r.source_strength.col(j);

  std::vector<double> theta(static_cast<std::size_t>(n_theta) + 1);
  const double dth = 2.0 * pi / n_theta;
  for (int i = 0; i < n_theta; ++i) theta[static_cast<std::size_t>(i)] = i * dth;
  theta.back() = beta;
  const std::vector<cd> h = body.kochin_function(sigma, K, theta);

  double h2 = 0.0, h2c = 0.0, h2s = 0.0;
  for (int i = 0; i < n_theta; ++i) {
    const double a = std::norm(h[static_cast<std::size_t>(i)]) * dth;
    h2 += a;
    h2c += a * std::cos(theta[static_cast<std::size_t>(i)]);
    h2s += a * std::sin(theta[static_cast<std::size_t>(i)]);
  }
  const double re_h_beta = h.back().real();
  MeanDrift d;
  d.surge = 2.0 * pi * rho * (w * std::cos(beta) * re_h_beta - K * K * h2c);
  d.sway = 2.0 * pi * rho * (w * std::sin(beta) * re_h_beta - K * K * h2s);
  const double flux = w * K * h2;
  d.energy_residual = flux > 0.0 ? (g * re_h_beta - flux) / flux : 0.0;
  return d;
}

Vector6cd floating_response(const FrequencyResult& r, std::size_t heading_index,
                            const Matrix6d& mass, const Matrix6d& restoring) {
  if (heading_index >= r.froude_krylov.size() || heading_index >= r.diffraction.size())
    throw std::invalid_argument("floating_response: heading index " +
                                std::to_string(heading_index) + " out of range");
  const double w = r.omega;
  const Eigen::Matrix<cd, 6, 6> lhs = (-w * w * (mass + r.added_mass) + restoring).cast<cd>() +
                                       cd(0.0, w) * r.damping.cast<cd>();
  const Vector6cd x = r.froude_krylov[heading_index] + r.diffraction[heading_index];
  return lhs.partialPivLu().solve(x);
}

}  // namespace broach::radiation

#include "solver/radiation/retardation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace broach::radiation {
namespace {
constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;

// The tail is integrated on a geometric grid from ω_N to tail_span ω_N, ratio tail_ratio
// (piecewise-linear interpolation error of ω^-n about n(n+1)/8 (ratio − 1)², 0.1% at n = 2).
constexpr double tail_span = 1000.0;
constexpr double tail_ratio = 1.03;

// E0(θ) = ∫_0^1 e^{iθx} dx and E1(θ) = ∫_0^1 x e^{iθx} dx; power series for |θ| < 1,
// where the closed forms lose digits to cancellation.
void filon_moments(double theta, cd& e0, cd& e1) {
  if (std::abs(theta) < 1.0) {
    cd term(1.0, 0.0);  // (iθ)^k / k!
    e0 = 0.0;
    e1 = 0.0;
    for (int k = 0; k < 20; ++k) {
      e0 += term / double(k + 1);
      e1 += term / double(k + 2);
      term *= cd(0.0, theta) / double(k + 1);
    }
    return;
  }
  const cd e = std::exp(cd(0.0, theta));
  const cd it(0.0, theta);
  e0 = (e - 1.0) / it;
  e1 = e / it + (e - 1.0) / (theta * theta);
}

// Per-node weights c_k with ∫ f(x) e^{isx} dx = Σ c_k f_k for piecewise-linear f.
std::vector<cd> fourier_weights(const std::vector<double>& x, double s) {
  std::vector<cd> c(x.size(), cd(0.0, 0.0));
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double h = x[k + 1] - x[k];
    cd e0, e1;
    filon_moments(h * s, e0, e1);
    const cd ph = h * std::exp(cd(0.0, s * x[k]));
    c[k] += ph * (e0 - e1);
    c[k + 1] += ph * e1;
  }
  return c;
}

// Below ω_1: B = B(ω_1) (ω/ω_1)³ on low_nodes equal intervals.
constexpr int low_nodes = 16;
constexpr double low_exponent = 3.0;

// Nodes of the B(ω) interpolant: the low-frequency ramp from 0, the database frequencies,
// the geometric tail grid.
std::vector<double> omega_nodes(const std::vector<double>& omega) {
  std::vector<double> w;
  w.reserve(omega.size() + 300);
  for (int j = 0; j < low_nodes; ++j) w.push_back(omega.front() * j / low_nodes);
  w.insert(w.end(), omega.begin(), omega.end());
  const double last = omega.back();
  for (double x = last * tail_ratio; x < tail_span * last * (1 + 1e-12); x *= tail_ratio)
    w.push_back(x);
  return w;
}

// B on the nodes: the low-frequency ramp, the database values, then the tail.
std::vector<double> node_values(const std::vector<double>& omega, const std::vector<double>& b,
                                const DampingTail& tail, std::size_t n_nodes) {
  std::vector<double> v;
  v.reserve(n_nodes);
  for (int j = 0; j < low_nodes; ++j)
    v.push_back(b.front() * std::pow(double(j) / low_nodes, low_exponent));
  v.insert(v.end(), b.begin(), b.end());
  const double last = omega.back();
  double x = last * tail_ratio;
  while (v.size() < n_nodes) {
    v.push_back(tail.b_last * std::pow(last / x, tail.exponent));
    x *= tail_ratio;
  }
  return v;
}

// ∫ of the tail beyond the grid (t = 0 only; for t > 0 it oscillates to ~ B(ω_max)/t).
double tail_remainder(const DampingTail& tail, double last) {
  return tail.b_last * last * std::pow(1.0 / tail_span, tail.exponent - 1) / (tail.exponent - 1);
}

std::vector<double> time_nodes(const RetardationFunctions& r) {
  std::vector<double> t(r.K.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = r.dt_s * static_cast<double>(k);
  return t;
}

// ∫_0^T K(t) e^{iωt} dt per term.
Eigen::Matrix<cd, 6, 6> kernel_fourier(const RetardationFunctions& r, double omega) {
  const std::vector<cd> c = fourier_weights(time_nodes(r), omega);
  Eigen::Matrix<cd, 6, 6> out = Eigen::Matrix<cd, 6, 6>::Zero();
  for (std::size_t k = 0; k < c.size(); ++k) out += c[k] * r.K[k].cast<cd>();
  return out;
}
}  // namespace

std::complex<double> linear_fourier(const double* x, const double* f, std::size_t n, double s) {
  const std::vector<cd> c = fourier_weights(std::vector<double>(x, x + n), s);
  cd sum(0.0, 0.0);
  for (std::size_t k = 0; k < n; ++k) sum += c[k] * f[k];
  return sum;
}

DampingTail fit_damping_tail(const std::vector<double>& omega, const std::vector<double>& b) {
  DampingTail t;
  const std::size_t n = omega.size();
  t.b_last = b.back();
  if (t.b_last == 0.0) return t;
  const std::size_t m = std::max<std::size_t>(3, n / 4);
  if (n < 3) return t;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const std::size_t first = n - std::min(m, n);
  for (std::size_t k = first; k < n; ++k) {
    if (b[k] == 0.0 || (b[k] > 0) != (t.b_last > 0)) return t;  // sign change: default n
    const double x = std::log(omega[k]), y = std::log(std::abs(b[k]));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double cnt = static_cast<double>(n - first);
  const double slope = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
  t.exponent = std::clamp(-slope, 2.0, 8.0);
  return t;
}

std::vector<double> damping_cosine_transform(const std::vector<double>& omega,
                                             const std::vector<double>& b, const DampingTail& tail,
                                             const std::vector<double>& times) {
  const std::vector<double> w = omega_nodes(omega);
  const std::vector<double> v = node_values(omega, b, tail, w.size());
  std::vector<double> out;
  out.reserve(times.size());
  for (double t : times) {
    double k = 2.0 / pi * std::real(linear_fourier(w.data(), v.data(), w.size(), t));
    if (t == 0.0) k += 2.0 / pi * tail_remainder(tail, omega.back());
    out.push_back(k);
  }
  return out;
}

Matrix6d RetardationFunctions::K_at(double t) const {
  t = std::abs(t);
  const double x = t / dt_s;
  const std::size_t i = static_cast<std::size_t>(x);
  if (i + 1 >= K.size()) return i + 1 == K.size() && x == double(i) ? K.back() : Matrix6d::Zero();
  const double f = x - double(i);
  return (1 - f) * K[i] + f * K[i + 1];
}

RetardationFunctions retardation_functions(const HydroDatabase& db, const RetardationOptions& opt) {
  std::ostringstream bad;
  const std::size_t nw = db.omega_rad_s.size();
  if (nw < 2) bad << "database: at least 2 frequencies needed, got " << nw << "; ";
  if (db.damping.size() != nw)
    bad << "database: " << db.damping.size() << " damping matrices for " << nw << " frequencies; ";
  for (std::size_t k = 0; k < nw; ++k) {
    if (!(db.omega_rad_s[k] > 0))
      bad << "database: omega[" << k << "] = " << db.omega_rad_s[k] << " not > 0; ";
    if (k > 0 && !(db.omega_rad_s[k] > db.omega_rad_s[k - 1]))
      bad << "database: omega not increasing at " << k << "; ";
  }
  if (!(opt.dt_s > 0)) bad << "dt_s = " << opt.dt_s << " not > 0; ";
  if (!(opt.duration_s > opt.dt_s)) bad << "duration_s = " << opt.duration_s << " not > dt_s; ";
  if (!bad.str().empty()) throw std::invalid_argument("retardation_functions: " + bad.str());

  RetardationFunctions r;
  r.dt_s = opt.dt_s;
  r.added_mass_infinite = db.added_mass_infinite;
  const std::size_t nt = static_cast<std::size_t>(std::llround(opt.duration_s / opt.dt_s)) + 1;
  r.K.assign(nt, Matrix6d::Zero());
  r.H.assign(nt, Matrix6d::Zero());
  const std::vector<double> w = omega_nodes(db.omega_rad_s);

  // Terms that are zero (by symmetry) stay zero; the scale is the largest diagonal damping.
  double scale = 0;
  for (const Matrix6d& B : db.damping) scale = std::max(scale, B.diagonal().cwiseAbs().maxCoeff());
  Eigen::MatrixXd values(w.size(), 36);
  std::vector<int> active;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      std::vector<double> b(nw);
      double mx = 0;
      for (std::size_t k = 0; k < nw; ++k) {
        b[k] = db.damping[k](i, j);
        mx = std::max(mx, std::abs(b[k]));
      }
      if (!(mx > 1e-12 * scale)) continue;
      r.tails[i][j] = fit_damping_tail(db.omega_rad_s, b);
      const std::vector<double> v = node_values(db.omega_rad_s, b, r.tails[i][j], w.size());
      values.col(6 * i + j) =
          Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
      active.push_back(6 * i + j);
    }
  // K(t_k) = (2/π) Re Σ_n c_n(t_k) B(ω_n): the weights are shared by every term.
  for (std::size_t k = 0; k < nt; ++k) {
    const double t = opt.dt_s * static_cast<double>(k);
    const std::vector<cd> c = fourier_weights(w, t);
    Eigen::RowVectorXd re(static_cast<Eigen::Index>(w.size()));
    for (std::size_t n = 0; n < w.size(); ++n) re(static_cast<Eigen::Index>(n)) = c[n].real();
    for (int a : active) {
      double kij = 2.0 / pi * re.dot(values.col(a));
      if (k == 0) kij += 2.0 / pi * tail_remainder(r.tails[a / 6][a % 6], db.omega_rad_s.back());
      r.K[k](a / 6, a % 6) = kij;
    }
  }
  for (std::size_t k = 1; k < nt; ++k) r.H[k] = r.H[k - 1] + 0.5 * opt.dt_s * (r.K[k - 1] + r.K[k]);
  return r;
}

Matrix6d ogilvie_damping(const RetardationFunctions& r, double omega) {
  return kernel_fourier(r, omega).real();
}

Matrix6d ogilvie_added_mass(const RetardationFunctions& r, double omega) {
  return r.added_mass_infinite - kernel_fourier(r, omega).imag() / omega;
}

Matrix6d ogilvie_zero_frequency_added_mass(const RetardationFunctions& r) {
  Matrix6d m = Matrix6d::Zero();
  for (std::size_t k = 1; k < r.K.size(); ++k) {
    const double t0 = r.dt_s * double(k - 1), t1 = r.dt_s * double(k);
    m += 0.5 * r.dt_s * (t0 * r.K[k - 1] + t1 * r.K[k]);
  }
  return r.added_mass_infinite - m;
}

Matrix6d ogilvie_infinite_added_mass(const HydroDatabase& db, const RetardationFunctions& r) {
  Matrix6d sum = Matrix6d::Zero();
  for (std::size_t k = 0; k < db.omega_rad_s.size(); ++k) {
    const double w = db.omega_rad_s[k];
    sum += db.added_mass[k] + kernel_fourier(r, w).imag() / w;
  }
  return sum / static_cast<double>(db.omega_rad_s.size());
}

}  // namespace broach::radiation

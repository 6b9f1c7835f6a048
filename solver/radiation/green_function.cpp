#include "solver/radiation/green_function.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace broach::radiation {

namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr double euler_gamma = 0.57721566490153286061;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n from the Chebyshev guess).
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gauss_legendre(int n) {
  GaussRule r;
  r.x.resize(n);
  r.w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = 0.0;
      for (int k = 1; k <= n; ++k) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p2) / k;
      }
      const double dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) {
        r.x[i] = z;
        r.w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        break;
      }
      r.x[i] = z;
      r.w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
  return r;
}

const GaussRule& gauss16() {
  static const GaussRule r = gauss_legendre(16);
  return r;
}
const GaussRule& gauss4() {
  static const GaussRule r = gauss_legendre(4);
  return r;
}

/// Σ over panels of width ≤ h of the rule on [a, b]; f returns two values summed at once.
template <class F>
std::array<double, 2> integrate2(F&& f, double a, double b, double h, const GaussRule& rule) {
  std::array<double, 2> sum{0.0, 0.0};
  if (!(b > a)) return sum;
  const int panels = std::max(1, static_cast<int>(std::ceil((b - a) / h)));
  const double width = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width, half = 0.5 * width;
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      const auto v = f(mid + half * rule.x[q]);
      sum[0] += rule.w[q] * half * v[0];
      sum[1] += rule.w[q] * half * v[1];
    }
  }
  return sum;
}

/// M0 = ∫_0^∞ e^{−x sinh v} dv = (π/2)(H0 − Y0)(x) and M1 = ∫_0^∞ sinh v e^{−x sinh v} dv
/// = −(π/2)(H0 − Y0)′(x), x > 0. The integrand is below e^{−60} beyond x sinh v = 60.
std::array<double, 2> m0_m1(double x) {
  const double vmax = std::asinh(60.0 / x);
  return integrate2(
      [x](double v) {
        const double s = std::sinh(v), e = std::exp(-x * s);
        return std::array<double, 2>{e, s * e};
      },
      0.0, vmax, 0.5, gauss16());
}

/// g0 = −(π/2)(H0 + Y0)(X) + ln X and g1 = −(π/2)(H0 + Y0)′(X) + 1/X: the free-surface
/// values with their logarithmic and 1/X singularities removed (limits at X = 0:
/// ln 2 − γ and −1).
std::array<double, 2> g0_g1(double X) {
  if (X <= 0.0) return {std::numbers::ln2 - euler_gamma, -1.0};
  const auto m = m0_m1(X);
  const double g0 = -m[0] - pi * std::cyl_neumann(0.0, X) + std::log(X);
  const double g1 = m[1] + pi * std::cyl_neumann(1.0, X) + 1.0 / X;
  return {g0, g1};
}

/// P = ∫_t0^t1 (e^t − 1)/√(X² + t²) dt and Q = X ∫_t0^t1 (e^t − 1)/(X² + t²)^{3/2} dt with
/// a plain rule (the integrand is smooth where t0 ≥ 1 or X ≥ 1).
std::array<double, 2> pq_plain(double X, double t0, double t1, double h, const GaussRule& rule) {
  return integrate2(
      [X](double t) {
        const double em1 = std::expm1(t), s2 = X * X + t * t, s = std::sqrt(s2);
        return std::array<double, 2>{em1 / s, X * em1 / (s2 * s)};
      },
      t0, t1, h, rule);
}

/// The same integrals over [0, t1] for X < 1 with t = X sinh u, which removes the peak of
/// width X at t = 0: P = ∫ (e^{X sinh u} − 1) du, Q = ∫ [expm1(X sinh u)/X] / cosh² u du.
/// At X = 0: P = ∫_0^t1 (e^t − 1)/t dt and Q = 1 (the limit X → 0⁺ for t1 > 0).
std::array<double, 2> pq_near(double X, double t1) {
  if (t1 <= 0.0) return {0.0, 0.0};
  if (X <= 0.0) {
    const auto p = integrate2(
        [](double t) {
          return std::array<double, 2>{t > 0 ? std::expm1(t) / t : 1.0, 0.0};
        },
        0.0, t1, 0.5, gauss16());
    return {p[0], 1.0};
  }
  const double umax = std::asinh(t1 / X);
  return integrate2(
      [X](double u) {
        const double em1 = std::expm1(X * std::sinh(u)), c = std::cosh(u);
        return std::array<double, 2>{em1, em1 / X / (c * c)};
      },
      0.0, umax, 0.5, gauss16());
}

/// T0, T1 (the regular parts, see the header) at (X, Y) from the exact representation.
std::array<double, 2> regular_parts_direct(double X, double Y) {
  const auto g = g0_g1(X);
  std::array<double, 2> pq{0.0, 0.0};
  if (X < 1.0) {
    const double ta = std::min(Y, 1.0);
    pq = pq_near(X, ta);
    if (Y > ta) {
      const auto b = pq_plain(X, ta, Y, 0.5, gauss16());
      pq[0] += b[0];
      pq[1] += b[1];
    }
  } else {
    pq = pq_plain(X, 0.0, Y, 0.5, gauss16());
  }
  const double e = std::exp(-Y);
  const double t0 = e * (g[0] - pq[0]);
  double t1 = e * (g[1] + pq[1]);
  if (X <= 0.0) t1 = Y > 0.0 ? 0.0 : -1.0;  // I is even in X: ∂I/∂X = 0 on the axis
  return {t0, t1};
}

WaveTerm assemble(double X, double Y, double rho, double t0, double t1, double j0, double j1) {
  const double e = std::exp(-Y);
  const double I = t0 - e * std::log(Y + rho);
  const double IX = t1 - (X > 0.0 ? e * X / (rho * (rho + Y)) : 0.0);
  WaveTerm w;
  w.value = cd(I, -pi * e * j0);
  w.d_dx = cd(IX, pi * e * j1);
  w.d_dy = -w.value - 1.0 / rho;
  return w;
}

// ---- tables --------------------------------------------------------------------------

/// The 2D grid in X and in Y: step 0.01 on [0, 2], 0.05 on [2, 26].
constexpr int fine_steps = 200;
constexpr double fine_h = 0.01;
constexpr double coarse_h = 0.05;
constexpr int coarse_steps = 480;
constexpr int grid_n = fine_steps + coarse_steps + 1;
constexpr double far_rho = 25.0;

double grid_node(int i) { return i <= fine_steps ? fine_h * i : 2.0 + coarse_h * (i - fine_steps); }
/// 1D tables of J0, J1 (0 ≤ x ≤ 400) and Y0, Y1 (1 ≤ x ≤ 400), step 0.02.
constexpr double bessel_h = 0.02;
constexpr double bessel_max = 400.0;
constexpr double neumann_min = 1.0;

struct Tables {
  std::vector<double> node;    // grid_n
  std::vector<double> t0, t1;  // grid_n x grid_n, [ix * grid_n + iy]
  std::vector<double> j0, j1, y0, y1;
  int bessel_n = 0;

  Tables() {
    node.resize(grid_n);
    for (int i = 0; i < grid_n; ++i) node[i] = grid_node(i);
    t0.assign(static_cast<std::size_t>(grid_n) * grid_n, 0.0);
    t1.assign(t0.size(), 0.0);
    const int near_end = 100;  // node index of Y = 1
    for (int ix = 0; ix < grid_n; ++ix) {
      const double X = node[ix];
      const auto g = g0_g1(X);
      double P = 0.0, Q = 0.0;
      for (int iy = 0; iy < grid_n; ++iy) {
        const double Y = node[iy];
        if (X < 1.0 && iy <= near_end) {
          const auto pq = pq_near(X, Y);
          P = pq[0];
          Q = pq[1];
        } else if (iy > 0) {
          const auto pq = pq_plain(X, node[iy - 1], Y, 1.0, gauss4());
          P += pq[0];
          Q += pq[1];
        }
        const double e = std::exp(-Y);
        const std::size_t k = static_cast<std::size_t>(ix) * grid_n + iy;
        t0[k] = e * (g[0] - P);
        t1[k] = X <= 0.0 ? (Y > 0.0 ? 0.0 : -1.0) : e * (g[1] + Q);
      }
    }
    bessel_n = static_cast<int>(bessel_max / bessel_h) + 1;
    j0.resize(bessel_n);
    j1.resize(bessel_n);
    y0.resize(bessel_n);
    y1.resize(bessel_n);
    for (int i = 0; i < bessel_n; ++i) {
      const double x = bessel_h * i;
      j0[i] = std::cyl_bessel_j(0.0, x);
      j1[i] = std::cyl_bessel_j(1.0, x);
      const double xn = std::max(x, 0.5 * neumann_min);  // below the range: not used
      y0[i] = std::cyl_neumann(0.0, xn);
      y1[i] = std::cyl_neumann(1.0, xn);
    }
  }

  /// Uniform-grid cubic interpolation of a 1D table.
  double interp1(const std::vector<double>& f, double x) const {
    const double s = x / bessel_h;
    const int i = std::clamp(static_cast<int>(s) - 1, 0, bessel_n - 4);
    const double u = s - i;  // in [0, 4): nodes at 0, 1, 2, 3
    const double w0 = -(u - 1) * (u - 2) * (u - 3) / 6.0, w1 = u * (u - 2) * (u - 3) / 2.0,
                 w2 = -u * (u - 1) * (u - 3) / 2.0, w3 = u * (u - 1) * (u - 2) / 6.0;
    return w0 * f[i] + w1 * f[i + 1] + w2 * f[i + 2] + w3 * f[i + 3];
  }
  double J0(double x) const {
    return x < bessel_max - 1 ? interp1(j0, x) : std::cyl_bessel_j(0.0, x);
  }
  double J1(double x) const {
    return x < bessel_max - 1 ? interp1(j1, x) : std::cyl_bessel_j(1.0, x);
  }
  double Y0(double x) const {
    return (x >= neumann_min && x < bessel_max - 1) ? interp1(y0, x) : std::cyl_neumann(0.0, x);
  }
  double Y1(double x) const {
    return (x >= neumann_min && x < bessel_max - 1) ? interp1(y1, x) : std::cyl_neumann(1.0, x);
  }

  /// The 4-node stencil of v and its cubic Lagrange weights. The stencil stays inside one
  /// uniform part of the grid (step 0.01 below 2, 0.05 above), so the weights have the
  /// closed form of equally spaced nodes (no divisions; this is the hot path).
  static int stencil(double v, double* w) {
    int start;
    double u;
    if (v < 2.0) {
      start = std::clamp(static_cast<int>(v * (1.0 / fine_h)) - 1, 0, fine_steps - 3);
      u = v * (1.0 / fine_h) - start;
    } else {
      start = std::clamp(fine_steps + static_cast<int>((v - 2.0) * (1.0 / coarse_h)) - 1,
                         fine_steps, grid_n - 4);
      u = (v - 2.0) * (1.0 / coarse_h) - (start - fine_steps);
    }
    const double u1 = u - 1.0, u2 = u - 2.0, u3 = u - 3.0;
    w[0] = -u1 * u2 * u3 * (1.0 / 6.0);
    w[1] = u * u2 * u3 * 0.5;
    w[2] = -u * u1 * u3 * 0.5;
    w[3] = u * u1 * u2 * (1.0 / 6.0);
    return start;
  }

  std::array<double, 2> regular(double X, double Y) const {
    double wx[4], wy[4];
    const int cx = stencil(X, wx);
    const int cy = stencil(Y, wy);
    double a = 0.0, b = 0.0;
    for (int i = 0; i < 4; ++i) {
      const std::size_t row = static_cast<std::size_t>(cx + i) * grid_n + cy;
      double sa = 0.0, sb = 0.0;
      for (int j = 0; j < 4; ++j) {
        sa += wy[j] * t0[row + j];
        sb += wy[j] * t1[row + j];
      }
      a += wx[i] * sa;
      b += wx[i] * sb;
    }
    return {a, b};
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

/// ρ ≥ 25: I ≈ −π e^{−Y} Y0(X) − Σ n! P_n(c)/ρ^{n+1}, ∂I/∂X ≈ π e^{−Y} Y1(X) +
/// (X/ρ²) Σ n! P′_{n+1}(c)/ρ^{n+1}, c = Y/ρ, truncated at the smallest term.
WaveTerm far_field(double X, double Y, double rho, const Tables* t) {
  const double c = Y / rho;
  double p_prev = 1.0, p = c;       // P_0, P_1
  double dp_prev = 0.0, dp = 1.0;   // P′_0, P′_1
  double a = 1.0 / rho;             // n!/ρ^{n+1}
  double s = a * 1.0, sx = a * dp;  // n = 0 terms: P_0, P′_1
  for (int n = 1; n < 200; ++n) {
    const double a_next = a * n / rho;
    if (a_next > a || a_next < 1e-18 * s) break;
    a = a_next;
    // now P_n = p, P′_n = dp; need P′_{n+1} = c P′_n + (n+1) P_n
    const double dp_next = c * dp + (n + 1) * p;
    s += a * p;
    sx += a * dp_next;
    const double p_next = ((2.0 * n + 1.0) * c * p - n * p_prev) / (n + 1.0);
    p_prev = p;
    p = p_next;
    dp_prev = dp;
    dp = dp_next;
  }
  (void)dp_prev;
  const double e = std::exp(-Y);
  double y0 = 0.0, y1 = 0.0, j0, j1;
  if (t) {
    j0 = t->J0(X);
    j1 = t->J1(X);
    if (e > 1e-300 && X > 1e-300) {
      y0 = t->Y0(X);
      y1 = t->Y1(X);
    }
  } else {
    j0 = std::cyl_bessel_j(0.0, X);
    j1 = std::cyl_bessel_j(1.0, X);
    if (e > 1e-300 && X > 1e-300) {
      y0 = std::cyl_neumann(0.0, X);
      y1 = std::cyl_neumann(1.0, X);
    }
  }
  const double I = -pi * e * y0 - s;
  const double IX = pi * e * y1 + X / (rho * rho) * sx;
  WaveTerm w;
  w.value = cd(I, -pi * e * j0);
  w.d_dx = cd(IX, pi * e * j1);
  w.d_dy = -w.value - 1.0 / rho;
  return w;
}

void check_xy(double X, double Y) {
  if (!(X >= 0.0) || !(Y >= 0.0) || !std::isfinite(X) || !std::isfinite(Y) ||
      (X == 0.0 && Y == 0.0))
    throw std::invalid_argument("free-surface Green function: need X >= 0, Y >= 0, not both 0");
}

}  // namespace

double struve_h0_minus_y0(double x) { return 2.0 / pi * m0_m1(x)[0]; }

WaveTerm wave_term_direct(double X, double Y) {
  check_xy(X, Y);
  const double rho = std::hypot(X, Y);
  const auto t = regular_parts_direct(X, Y);
  return assemble(X, Y, rho, t[0], t[1], std::cyl_bessel_j(0.0, X), std::cyl_bessel_j(1.0, X));
}

WaveTerm wave_term(double X, double Y) {
  check_xy(X, Y);
  const Tables& t = tables();
  const double rho = std::sqrt(X * X + Y * Y);
  if (rho >= far_rho) return far_field(X, Y, rho, &t);
  const auto r = t.regular(X, Y);
  return assemble(X, Y, rho, r[0], r[1], t.J0(X), t.J1(X));
}

GreenValue free_surface_green_wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                        double K) {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::sqrt(dx * dx + dy * dy);
  const double X = K * R, Y = std::max(0.0, -K * (x.z() + xi.z()));
  const WaveTerm w = wave_term(X, Y);
  GreenValue g;
  g.value = 2.0 * K * w.value;
  const cd radial = 2.0 * K * K * w.d_dx;
  g.gradient = Eigen::Vector3cd::Zero();
  if (R > 0.0) {
    g.gradient.x() = radial * (dx / R);
    g.gradient.y() = radial * (dy / R);
  }
  g.gradient.z() = -2.0 * K * K * w.d_dy;  // ∂Y/∂z = −K
  return g;
}

GreenValue free_surface_green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  GreenValue g = free_surface_green_wave_part(x, xi, K);
  const Eigen::Vector3d d = x - xi;
  const Eigen::Vector3d dm(x.x() - xi.x(), x.y() - xi.y(), x.z() + xi.z());
  const double r = d.norm(), rm = dm.norm();
  g.value += 1.0 / r + 1.0 / rm;
  g.gradient += (-d / (r * r * r) - dm / (rm * rm * rm)).cast<std::complex<double>>();
  return g;
}

}  // namespace broach::radiation

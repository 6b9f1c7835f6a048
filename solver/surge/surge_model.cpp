#include "solver/surge/surge_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "solver/core/json_reader.hpp"
#include "solver/core/text.hpp"

namespace broach::surge {
namespace {
constexpr double kPi = std::numbers::pi;


// Positive root of a n^2 + b n + c = 0 (a > 0); NaN when there is none.
double positive_root(double a, double b, double c) {
  const double d = b * b - 4 * a * c;
  if (d < 0) return std::numeric_limits<double>::quiet_NaN();
  const double n = (-b + std::sqrt(d)) / (2 * a);
  return n > 0 ? n : std::numeric_limits<double>::quiet_NaN();
}

double binomial(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}
}  // namespace

double SurgeModel::k() const { return 2 * kPi / wavelength_m; }
double SurgeModel::celerity() const { return std::sqrt(g_m_s2 / k()); }
double SurgeModel::froude(double u) const { return u / std::sqrt(g_m_s2 * length_m); }
double SurgeModel::resistance(double u) const {
  double r = 0, p = 1;
  for (double c : resistance_coeffs) {
    r += c * p;
    p *= u;
  }
  return r;
}

PlanarSurge SurgeModel::planar(double n) const {
  PlanarSurge s;
  s.M = M();
  s.f = wave_force_amplitude_N;
  s.k = k();
  const double c = celerity();
  s.P = [this, c, n](double v) { return net_force(c + v, n); };
  return s;
}

double SurgeModel::broach_xi_over_lambda(double xi_model) const {
  double x = (xi_model + 0.5 * wavelength_m - wave_force_phase_rad / k()) / wavelength_m;
  return x - std::floor(x);
}

void check(const SurgeModel& m, const std::string& w, InputIssues& is) {
  auto bad = [&](const std::string& key, const std::string& msg) { is.add(w + "/" + key, msg); };
  if (!(m.mass_kg > 0)) bad("mass_kg", "mass must be > 0, got " + short_text(m.mass_kg));
  if (!(m.added_mass_kg >= 0)) bad("added_mass_kg", "added mass must be >= 0, got " + short_text(m.added_mass_kg));
  if (!(m.length_m > 0)) bad("length_m", "length must be > 0, got " + short_text(m.length_m));
  if (!(m.wavelength_m > 0)) bad("wavelength_m", "wavelength must be > 0, got " + short_text(m.wavelength_m));
  if (!(m.g_m_s2 > 0)) bad("g", "g must be > 0, got " + short_text(m.g_m_s2));
  if (!(m.wave_force_amplitude_N > 0))
    bad("wave_force_amplitude_N", "the wave force amplitude must be > 0 (with f <= 0 there are no "
                                  "surf-riding equilibria), got " + short_text(m.wave_force_amplitude_N));
  if (!(m.tau0 > 0))
    bad("thrust_coeffs", "tau0 (thrust per n^2) must be > 0: the thrust must grow with the setting, got " +
                             short_text(m.tau0));
  if (m.resistance_coeffs.empty()) bad("resistance_coeffs", "at least one coefficient expected");
  for (double r : m.resistance_coeffs)
    if (!std::isfinite(r)) bad("resistance_coeffs", "coefficients must be finite");
}

SurgeModel read_surge_model(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "cannot open the surge model file");
  nlohmann::json j;
  try {
    f >> j;
  } catch (const std::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  InputIssues is;
  JsonReader r(j, "", is);
  SurgeModel m;
  if (!r.ok()) {
    is.add(path, "expected a JSON object");
    is.throw_if_any();
  }
  m.mass_kg = r.number("mass_kg");
  m.added_mass_kg = r.number("added_mass_kg");
  m.length_m = r.number("length_m");
  m.resistance_coeffs = r.numbers("resistance_coeffs");
  const std::vector<double> t = r.numbers("thrust_coeffs");
  if (t.size() == 3) {
    m.tau0 = t[0];
    m.tau1 = t[1];
    m.tau2 = t[2];
  } else if (r.has("thrust_coeffs")) {
    is.add("/thrust_coeffs", "expected 3 numbers [tau0, tau1, tau2], got " + std::to_string(t.size()));
  }
  m.wave_force_amplitude_N = r.number("wave_force_amplitude_N");
  m.wavelength_m = r.number("wavelength_m");
  m.g_m_s2 = r.number_or("g", 9.81);
  r.reject_unknown();
  if (is.empty()) check(m, "", is);
  if (!is.empty()) {
    try {
      is.throw_if_any();
    } catch (const InputError& e) {
      std::vector<InputIssue> v = e.issues();
      for (auto& i : v) i.where = path + ":" + i.where;
      throw InputError(v);
    }
  }
  return m;
}

double calm_speed(const SurgeModel& m, double n) {
  // T - R > 0 at u -> 0+ (thrust tau0 n^2 > R(0) for a resistance through the origin);
  // scan outwards for the first sign change, then bisect.
  const double umax = 20 * m.celerity();
  const int N = 400;
  double a = 1e-9 * umax, fa = m.net_force(a, n);
  for (int i = 1; i <= N; ++i) {
    const double b = umax * i / N, fb = m.net_force(b, n);
    if ((fa > 0) && (fb <= 0)) {
      double lo = a, hi = b;
      for (int it = 0; it < 200 && hi - lo > 1e-14 * umax; ++it) {
        const double c = 0.5 * (lo + hi);
        (m.net_force(c, n) > 0 ? lo : hi) = c;
      }
      return 0.5 * (lo + hi);
    }
    a = b;
    fa = fb;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

SurgeThresholds surge_thresholds(const SurgeModel& m, const ThresholdOptions& opt) {
  {
    InputIssues is;
    check(m, "surge model", is);
    is.throw_if_any();
  }
  SurgeThresholds out;
  const double c = m.celerity(), f = m.wave_force_amplitude_N;
  out.celerity_mps = c;
  out.Fr_celerity = m.froude(c);
  // T(c; n) - R(c) = target is a quadratic in n.
  const double a2 = m.tau0, a1 = m.tau1 * c, a0 = m.tau2 * c * c - m.resistance(c);
  out.n_celerity = positive_root(a2, a1, a0);
  const double n_sn = positive_root(a2, a1, a0 + f);
  std::ostringstream where;
  where << "surge model (lambda " << m.wavelength_m << " m, f " << f << " N)";
  if (!std::isfinite(out.n_celerity))
    throw InputError(where.str(), "no positive setting gives thrust = resistance at the wave celerity c = " +
                                      short_text(c) + " m/s: no surf-riding equilibria in range");
  // No positive root: the wave alone holds the craft at c with the jet stopped
  // (R(c) - tau2 c^2 <= f), so equilibria exist at every setting; the saddle-node is then
  // reported at n = 0 (Fr 0) and the heteroclinic search starts from n = 0.
  out.saddle_node_at_zero = !std::isfinite(n_sn);
  auto point = [&](double n, const char* name) {
    ThresholdPoint p;
    p.n = n;
    const double U = calm_speed(m, n);
    // The saddle-node may fall below the speeds the resistance is known at: then its Fr is
    // not available (NaN, JSON null) while the other thresholds still are.
    if (!std::isfinite(U) && std::string(name) != "saddle-node")
      throw InputError(where.str(), std::string("no calm-water speed (T = R) at the ") + name +
                                        " threshold setting n = " + short_text(n));
    p.Fr = std::isfinite(U) ? m.froude(U) : std::numeric_limits<double>::quiet_NaN();
    const double r = std::clamp(m.net_force(c, n) / f, -1.0, 1.0);
    p.xi_over_lambda_stable = m.broach_xi_over_lambda(std::asin(r) / m.k());
    return p;
  };
  if (out.saddle_node_at_zero) {
    out.saddle_node = ThresholdPoint{0.0, 0.0, m.broach_xi_over_lambda(std::asin(std::clamp(m.net_force(c, 0) / f, -1.0, 1.0)) / m.k())};
  } else {
    out.saddle_node = point(n_sn, "saddle-node");
  }
  const double n_low = out.saddle_node_at_zero ? 0.0 : n_sn;

  // Heteroclinic: the gap changes sign between the saddle-node and the celerity setting
  // (surging next to the saddle-node, captured next to c). The shots right at the ends are
  // ill-conditioned (the eigenvalue at the saddle-node vanishes), so the first sign change
  // is looked for on a coarse grid of interior settings, then refined.
  const double w = out.n_celerity - n_low;
  auto gap = [&](double n) { return heteroclinic_gap(m.planar(n), -1, opt.shoot); };
  const int grid = 16;
  double lo = n_low + 1e-6 * w, g_lo = gap(lo), hi = lo, g_hi = g_lo;
  int shots = 1;
  for (int i = 1; i <= grid && g_lo > 0; ++i) {
    hi = i == grid ? out.n_celerity - 1e-6 * w : n_low + w * i / grid;
    g_hi = gap(hi);
    ++shots;
    if (g_hi < 0) break;
    lo = hi;
    g_lo = g_hi;
  }
  if (!(g_lo > 0 && g_hi < 0))
    throw InputError(where.str(), "the saddle's unstable manifold does not change fate between the saddle-node (n = " +
                                      short_text(n_low) + ") and the celerity setting (n = " + short_text(out.n_celerity) +
                                      "): no heteroclinic threshold (is dR/du - dT/du > 0?)");
  const Root root = find_root(gap, lo, hi, opt.n_rel_tol * out.n_celerity);
  out.heteroclinic = point(root.x, "heteroclinic");
  out.heteroclinic_bracket = root.bracket;
  out.heteroclinic_evaluations = root.evaluations + shots;

  // Melnikov: <T - R> over the separatrix v = -2A cos(k xi/2), with the orbit averages
  // <v^j> = (-2A)^j W_j, as a quadratic in n.
  const double A2 = -2 * m.planar(0).A();
  const int deg = std::max<int>(2, static_cast<int>(m.resistance_coeffs.size()) - 1);
  std::vector<double> mv(deg + 1);
  for (int j = 0; j <= deg; ++j) mv[j] = std::pow(A2, j) * wallis_mean(j);
  double K = m.tau2 * (c * c + 2 * c * mv[1] + mv[2]);
  for (std::size_t i = 0; i < m.resistance_coeffs.size(); ++i)
    for (std::size_t j = 0; j <= i; ++j)
      K -= m.resistance_coeffs[i] * binomial(static_cast<int>(i), static_cast<int>(j)) *
           std::pow(c, static_cast<double>(i - j)) * mv[j];
  const double n_mel = positive_root(m.tau0, m.tau1 * (c + mv[1]), K);
  if (!std::isfinite(n_mel))
    throw InputError(where.str(), "the Melnikov condition has no positive setting");
  out.melnikov = point(n_mel, "Melnikov");
  return out;
}

}  // namespace broach::surge

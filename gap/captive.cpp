#include "gap/captive.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "solver/calm_water.hpp"
#include "solver/equilibrium.hpp"
#include "solver/forces/resistance.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/json_reader.hpp"

namespace broach::gap {
namespace {
constexpr double kDeg = std::numbers::pi / 180;

// Standard normal deviates by Box-Muller from the raw 64-bit outputs (std::normal_distribution
// is implementation-defined; this is reproducible across standard libraries).
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : g_(seed) {}
  double operator()() {
    if (have_) {
      have_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(g_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(g_() >> 11) * 0x1.0p-53;          // [0, 1)
    const double r = std::sqrt(-2 * std::log(u1));
    spare_ = r * std::sin(2 * std::numbers::pi * u2);
    have_ = true;
    return r * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 g_;
  bool have_ = false;
  double spare_ = 0;
};
}  // namespace

namespace {
// The case as the rig measures it: with memoryless (constant) radiation, whatever the
// case's radiation model (captive.hpp).
Case memoryless(const Case& c) {
  return force_models_of(c).radiation.convolution ? with_section(c, "radiation", {{"model", "constant"}}) : c;
}
}  // namespace

CaptiveRig::CaptiveRig(const Case& c, const std::string& variant, const BuildOptions& build)
    : built_(std::make_unique<BuiltCraft>(build_craft_model(memoryless(c), variant, build))),
      env_(c.environment) {
  const Craft& craft = built_->craft;
  speed_basis_ = force_models_of(c).corrections.speed;
  basis_ = prime_basis(built_->geometry, env_, speed_basis_);
  resistance_config_ = force_models_of(c).resistance;
  const auto* resistance = dynamic_cast<const CalmWaterResistance*>(craft.find_model("resistance"));
  if (!resistance) throw std::logic_error("captive rig: the craft has no resistance model");
  // The built craft's k: the case's, plus any form-factor change of its corrections file.
  base_resistance_k_ = resistance->config().form_factor_k;
  z_rest_ = -built_->geometry.zG_above_water_m;
  trim_rest_ = built_->geometry.rest.pose.trim_rad;
  remake();
}

void CaptiveRig::remake() {
  const Craft& base = built_->craft;
  const auto* built = dynamic_cast<const CalmWaterResistance*>(base.find_model("resistance"));
  ResistanceConfig cfg = resistance_config_;
  cfg.form_factor_k = base_resistance_k_ + dk_;
  auto extra = std::make_shared<Corrections>(CorrectionsConfig{extra_, "", speed_basis_}, basis_);
  const Matrix6d extra_added_mass = extra->added_mass_b();
  craft_ = std::make_unique<const Craft>(with_models(
      base, base.body.added_mass_b,
      {{std::move(extra), "", extra_added_mass},
       {std::make_shared<CalmWaterResistance>(built_->geometry, env_, cfg, built->thrust_z_above_base_m()),
        "resistance"}}));
}

void CaptiveRig::set_extra_terms(const std::vector<CorrectionTerm>& terms) {
  extra_ = terms;
  remake();
}

void CaptiveRig::set_form_factor_delta(double dk) {
  dk_ = dk;
  remake();
}

double CaptiveRig::speed_of(double Fr) const { return craft_->froude_to_speed(Fr); }

Wrench CaptiveRig::tare(double phi) const {
  EquilibriumProblem p;
  p.state.position_e = Eigen::Vector3d(0, 0, z_rest_);
  p.state.euler_rad = Eigen::Vector3d(phi, trim_rest_, 0);
  p.free = {EquilibriumDof::heave, EquilibriumDof::pitch};
  const EquilibriumSolution s = solve_equilibrium(*craft_, p);
  if (!s.converged) throw std::runtime_error("captive: no hydrostatic equilibrium at heel " + std::to_string(phi / kDeg));
  return s.wrench;
}

CaptivePoint CaptiveRig::measure(TestType type, const std::vector<double>& in) const {
  const Craft& craft = *craft_;
  CaptivePoint out;
  const double Fr = in.at(0), U = speed_of(Fr);
  out.kinematics.U_mps = U;
  if (type == TestType::calm_water) {
    const CalmWaterState s = calm_water_equilibrium(craft, Fr, z_rest_, trim_rest_);
    out.values = {s.resistance_N, s.trim_rad / kDeg, s.sinkage_m};
    return out;
  }
  const double qX = basis_.force_scale() * U * U, qK = basis_.roll_scale() * U * U, qN = basis_.yaw_scale() * U * U;
  const Matrix6d& A = craft.body.added_mass_b;
  // One captive state: earth velocity, earth rotation rate, heel, heading, body accelerations.
  EquilibriumProblem p;
  p.reference_speed_mps = U;
  p.free = {EquilibriumDof::heave, EquilibriumDof::pitch};
  p.state.position_e = Eigen::Vector3d(0, 0, z_rest_);
  p.state.euler_rad = Eigen::Vector3d(0, trim_rest_, 0);
  auto solve = [&](const Eigen::Vector3d& v_e, const Eigen::Vector3d& w_e, double phi, double psi,
                   const Wrench& tare_w, const Vector6d& nudot, MotionState* state) {
    p.state.euler_rad.x() = phi;
    p.state.euler_rad.z() = psi;
    const Eigen::Matrix3d R = rotation_eb(p.state.euler_rad);
    p.state.velocity_b = R.transpose() * v_e;
    p.state.omega_b = R.transpose() * w_e;
    const EquilibriumSolution s = solve_equilibrium(craft, p);
    if (!s.converged) {
      std::ostringstream m;
      m << "captive " << test_name(type) << ": no equilibrium in heave and pitch at Fr " << Fr << " (residual "
        << s.residual << ")";
      throw std::runtime_error(m.str());
    }
    p.state.position_e = s.state.position_e;  // warm start for the next state
    p.state.euler_rad.y() = s.state.euler_rad.y();
    *state = s.state;
    return Vector6d(s.wrench.vector() - tare_w.vector() - A * nudot);
  };
  if (type == TestType::steady_drift || type == TestType::heel) {
    const double beta = type == TestType::steady_drift ? in.at(1) * kDeg : 0.0;
    const double phi = (type == TestType::steady_drift ? in.at(2) : in.at(1)) * kDeg;
    MotionState st;
    const Vector6d F = solve(U * Eigen::Vector3d(std::cos(beta), std::sin(beta), 0), Eigen::Vector3d::Zero(), phi,
                             0.0, tare(phi), Vector6d::Zero(), &st);
    out.kinematics.states.push_back(st);
    out.kinematics.nudot_b.push_back(Vector6d::Zero());
    if (type == TestType::steady_drift)
      out.values = {F(0) / qX, F(1) / qX, F(3) / qK, F(5) / qN};
    else
      out.values = {F(1) / qX, F(3) / qK, F(5) / qN};
    return out;
  }
  // Oscillations.
  const double w = in.at(1), amp = in.at(2);
  const Wrench tare0 = tare(0.0);
  std::vector<double> tau, Y, N;
  for (int k = 0; k < kOscillationSamples; ++k) {
    const double t = 2 * std::numbers::pi * k / kOscillationSamples;
    Eigen::Vector3d v_e, w_e = Eigen::Vector3d::Zero(), a_e = Eigen::Vector3d::Zero(),
                         alpha_e = Eigen::Vector3d::Zero();
    double psi = 0;
    if (type == TestType::sway_oscillation) {  // y = a sin(wt)
      v_e = Eigen::Vector3d(U, amp * w * std::cos(t), 0);
      a_e.y() = -amp * w * w * std::sin(t);
    } else {  // psi = psi_a sin(wt), velocity of G along the heading
      const double pa = amp * kDeg;
      psi = pa * std::sin(t);
      v_e = U * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0);
      w_e.z() = pa * w * std::cos(t);
      alpha_e.z() = -pa * w * w * std::sin(t);
    }
    // Body accelerations of the prescribed motion (the attitude is quasi-static):
    // sway: R^T (0, ydd, 0); pure yaw: the velocity turns with the body, so only rdot.
    const Eigen::Matrix3d R = rotation_eb(Eigen::Vector3d(0, p.state.euler_rad.y(), psi));
    Vector6d nudot;
    nudot << R.transpose() * a_e, R.transpose() * alpha_e;
    MotionState st;
    const Vector6d F = solve(v_e, w_e, 0.0, psi, tare0, nudot, &st);
    out.kinematics.states.push_back(st);
    out.kinematics.nudot_b.push_back(nudot);
    out.kinematics.phase_rad.push_back(t);
    tau.push_back(t);
    Y.push_back(F(1) / qX);
    N.push_back(F(5) / qN);
  }
  const auto [ys, yc] = first_harmonic(tau, Y);
  const auto [ns, nc] = first_harmonic(tau, N);
  out.values = {std::hypot(ys, yc), std::atan2(yc, ys) / kDeg, std::hypot(ns, nc), std::atan2(nc, ns) / kDeg};
  return out;
}

TestTable CaptiveRig::measure_table(const TestTable& prescribed, std::vector<PointKinematics>* kin) const {
  TestTable t;
  t.type = prescribed.type;
  if (kin) kin->clear();
  for (const auto& pt : prescribed.points) {
    CaptivePoint c = measure(t.type, pt.inputs);
    TestPoint q;
    q.inputs = pt.inputs;
    q.values = c.values;
    q.unc.assign(c.values.size(), std::nan(""));
    q.line = pt.line;
    t.points.push_back(std::move(q));
    if (kin) kin->push_back(std::move(c.kinematics));
  }
  return t;
}

std::pair<double, double> first_harmonic(const std::vector<double>& tau, const std::vector<double>& f) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(tau.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(tau.size()));
  for (std::size_t k = 0; k < tau.size(); ++k) {
    M.row(static_cast<Eigen::Index>(k)) << 1.0, std::sin(tau[k]), std::cos(tau[k]);
    b(static_cast<Eigen::Index>(k)) = f[k];
  }
  const Eigen::Vector3d x = M.colPivHouseholderQr().solve(b);
  return {x(1), x(2)};
}

std::vector<double> column_rms(const TestTable& t) {
  // Scaled by each column's largest magnitude, so that values near 1e308 do not overflow.
  const std::size_t m = value_columns(t.type).size();
  std::vector<double> scale(m, 0.0), r(m, 0.0);
  for (const auto& p : t.points)
    for (std::size_t j = 0; j < m; ++j) scale[j] = std::max(scale[j], std::abs(p.values[j]));
  for (const auto& p : t.points)
    for (std::size_t j = 0; j < m; ++j)
      if (scale[j] > 0) r[j] += (p.values[j] / scale[j]) * (p.values[j] / scale[j]);
  for (std::size_t j = 0; j < m; ++j)
    r[j] = t.points.empty() ? 0.0 : scale[j] * std::sqrt(r[j] / static_cast<double>(t.points.size()));
  return r;
}

void add_noise(TestTable& t, double rel, std::uint64_t seed) {
  Normal n(seed);
  const auto rms = column_rms(t);
  const bool osc = is_oscillation(t.type);
  for (auto& p : t.points) {
    p.unc.assign(p.values.size(), 0.0);
    if (!osc) {
      for (std::size_t j = 0; j < p.values.size(); ++j) {
        const double s = rel * rms[j];
        p.values[j] += s * n();
        p.unc[j] = s;
      }
      continue;
    }
    for (std::size_t j = 0; j + 1 < p.values.size(); j += 2) {  // (amp, phase) pairs
      const double s = rel * rms[j];
      const double a = p.values[j], ph = p.values[j + 1] * kDeg;
      const double in_phase = a * std::cos(ph) + s * n(), quad = a * std::sin(ph) + s * n();
      p.values[j] = std::hypot(in_phase, quad);
      p.values[j + 1] = std::atan2(quad, in_phase) / kDeg;
      p.unc[j] = s;
      p.unc[j + 1] = s / std::max(p.values[j], 1e-300) / kDeg;
    }
  }
}

void fill_default_uncertainty(TestTable& t, double rel) {
  const auto rms = column_rms(t);
  const bool osc = is_oscillation(t.type);
  // A default sigma needs a column with a finite, non-zero RMS: an all-zero column (or a
  // zero-amplitude oscillation) has no scale to take it from.
  const std::vector<std::string> cols = value_columns(t.type);
  InputIssues issues;
  const std::string where = t.file.empty() ? std::string(test_name(t.type)) + ".csv" : t.file.string();
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (osc && j % 2 == 1) continue;  // a phase takes its amplitude's
    bool needs = false;
    for (const auto& p : t.points) needs = needs || j >= p.unc.size() || std::isnan(p.unc[j]);
    if (needs && !(rms[j] > 0 && std::isfinite(rms[j])))
      issues.add(where, "column " + cols[j] + ": no usable uncertainty (" +
                            (rms[j] > 0 ? "its RMS is not finite" : "zero at every point") + "); give " + cols[j] +
                            "_unc, one standard deviation per row");
  }
  issues.throw_if_any();
  for (auto& p : t.points) {
    p.unc.resize(p.values.size(), std::nan(""));
    for (std::size_t j = 0; j < p.values.size(); ++j) {
      if (!std::isnan(p.unc[j])) continue;
      if (osc && j % 2 == 1) {
        const double sa = std::isnan(p.unc[j - 1]) ? std::max(rel * rms[j - 1], 1e-9) : p.unc[j - 1];
        p.unc[j] = sa / std::max(std::abs(p.values[j - 1]), 1e-300) / kDeg;
      } else {
        p.unc[j] = std::max(rel * rms[j], 1e-9);
      }
    }
  }
}

std::vector<std::string> observable_names(TestType t) {
  if (!is_oscillation(t)) return value_columns(t);
  return {"Yp_in_phase", "Yp_quadrature", "Np_in_phase", "Np_quadrature"};
}

std::vector<double> observables(TestType t, const std::vector<double>& v) {
  if (!is_oscillation(t)) return v;
  return {v[0] * std::cos(v[1] * kDeg), v[0] * std::sin(v[1] * kDeg), v[2] * std::cos(v[3] * kDeg),
          v[2] * std::sin(v[3] * kDeg)};
}

std::vector<double> observable_sigmas(TestType t, const std::vector<double>& v, const std::vector<double>& u) {
  if (!is_oscillation(t)) return u;
  std::vector<double> s;
  for (std::size_t j = 0; j < 4; j += 2) {
    const double a = v[j], ph = v[j + 1] * kDeg, sa = u[j], sp = u[j + 1] * kDeg;
    s.push_back(std::hypot(std::cos(ph) * sa, a * std::sin(ph) * sp));
    s.push_back(std::hypot(std::sin(ph) * sa, a * std::cos(ph) * sp));
  }
  return s;
}

}  // namespace broach::gap

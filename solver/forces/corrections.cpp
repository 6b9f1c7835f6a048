#include "solver/forces/corrections.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "solver/core/json_reader.hpp"
#include "solver/output_file.hpp"

namespace broach {
namespace {

constexpr std::array<CorrectionDof, 4> kDofs{CorrectionDof::X, CorrectionDof::Y, CorrectionDof::K,
                                             CorrectionDof::N};
constexpr std::array<Regressor, 13> kRegressors{
    Regressor::v,       Regressor::r,       Regressor::v_abs_v,     Regressor::r_abs_r,
    Regressor::v_abs_r, Regressor::r_abs_v, Regressor::phi,         Regressor::phi_abs_phi,
    Regressor::v_phi,   Regressor::u,       Regressor::vdot,        Regressor::rdot,
    Regressor::one};

int dof_row(CorrectionDof d) {
  switch (d) {
    case CorrectionDof::X:
      return 0;
    case CorrectionDof::Y:
      return 1;
    case CorrectionDof::K:
      return 3;
    case CorrectionDof::N:
      return 5;
  }
  return 1;
}

double dof_scale(CorrectionDof d, const PrimeBasis& b) {
  switch (d) {
    case CorrectionDof::X:
    case CorrectionDof::Y:
      return b.force_scale();
    case CorrectionDof::K:
      return b.roll_scale();
    case CorrectionDof::N:
      return b.yaw_scale();
  }
  return 0;
}

// U^2 f written out so that nothing divides by U (see the header).
double u2_times_regressor(Regressor reg, double U, double L, const MotionState& s) {
  const double u = s.velocity_b.x(), v = s.velocity_b.y(), r = s.omega_b.z();
  const double phi = s.euler_rad.x();
  switch (reg) {
    case Regressor::v:
      return U * v;
    case Regressor::r:
      return U * L * r;
    case Regressor::v_abs_v:
      return v * std::abs(v);
    case Regressor::r_abs_r:
      return L * L * r * std::abs(r);
    case Regressor::v_abs_r:
      return L * v * std::abs(r);
    case Regressor::r_abs_v:
      return L * r * std::abs(v);
    case Regressor::phi:
      return U * U * phi;
    case Regressor::phi_abs_phi:
      return U * U * phi * std::abs(phi);
    case Regressor::v_phi:
      return U * v * phi;
    case Regressor::u:
      return U * (u - U);
    case Regressor::one:
      return U * U;
    case Regressor::vdot:
    case Regressor::rdot:
      return 0;  // added mass, not a force
  }
  return 0;
}

std::string valid_names_hint() {
  return "expected <F>_<r> with F one of X, Y, K, N and r one of v, r, vav, rar, var, rav, "
         "phi, phiaphi, vphi, u, vdot, rdot, 0 (e.g. Y_v, N_vav, K_v, Y_vdot, X_0)";
}

std::optional<CorrectionDof> dof_from(std::string_view s) {
  for (auto d : kDofs)
    if (dof_name(d) == s) return d;
  return std::nullopt;
}
std::optional<Regressor> regressor_from_spelling(std::string_view s) {
  for (auto r : kRegressors)
    if (regressor_spelling(r) == s) return r;
  return std::nullopt;
}

// One element of a "terms" list: {"name", "value"[, "stderr"]} or
// {"force", "regressor", "coefficient"}.
std::optional<CorrectionTerm> read_term(JsonReader& t) {
  if (!t.ok()) return std::nullopt;
  std::optional<CorrectionTerm> out;
  if (t.has("name")) {
    const std::string name = t.string("name");
    const double value = t.number("value");
    t.number_or("stderr", 0.0, {.min = 0});  // informational (written by the model-gap workflow)
    if (!name.empty() && std::isfinite(value)) {
      out = find_term(name, value);
      if (!out)
        t.issues().add(t.path_of("name"),
                       "unknown correction term \"" + name + "\": " + valid_names_hint());
    }
  } else {
    const std::string f = t.string("force");
    const std::string reg = t.string("regressor");
    const double c = t.number("coefficient");
    const auto d = dof_from(f);
    const auto rr = regressor_from_spelling(reg);
    if (!f.empty() && !d)
      t.issues().add(t.path_of("force"), "unknown force \"" + f + "\": expected X, Y, K or N");
    if (!reg.empty() && !rr) {
      std::string list;
      for (auto x : kRegressors)
        list += (list.empty() ? "" : ", ") + std::string(regressor_spelling(x));
      t.issues().add(t.path_of("regressor"),
                     "unknown regressor \"" + reg + "\": expected one of " + list);
    }
    if (d && rr && std::isfinite(c)) out = CorrectionTerm{*d, *rr, c};
  }
  t.reject_unknown();
  return out;
}

std::vector<CorrectionTerm> read_terms(const nlohmann::json& list, const std::string& path,
                                       InputIssues& issues) {
  std::vector<CorrectionTerm> terms;
  if (!list.is_array()) {
    issues.add(path, "expected a list of terms, got " + list.dump());
    return terms;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonReader t(list[i], path + "/" + std::to_string(i), issues);
    if (auto term = read_term(t)) terms.push_back(*term);
  }
  return terms;
}

}  // namespace

double horizontal_speed(const MotionState& s) {
  return std::hypot(s.velocity_b.x(), s.velocity_b.y());
}

double PrimeBasis::speed_of(const ForceInput& in) const {
  if (speed == SpeedBasis::reference) return in.reference_speed_mps;
  return horizontal_speed(*in.state);
}

PrimeBasis prime_basis(const CraftGeometry& g, const Environment& env, SpeedBasis speed) {
  return PrimeBasis{env.rho_kg_m3, g.Lpp_m, g.B_wl_m, speed};
}

std::string_view dof_name(CorrectionDof d) {
  switch (d) {
    case CorrectionDof::X:
      return "X";
    case CorrectionDof::Y:
      return "Y";
    case CorrectionDof::K:
      return "K";
    case CorrectionDof::N:
      return "N";
  }
  return "?";
}

std::string_view regressor_spelling(Regressor r) {
  switch (r) {
    case Regressor::v:
      return "v'";
    case Regressor::r:
      return "r'";
    case Regressor::v_abs_v:
      return "v'|v'|";
    case Regressor::r_abs_r:
      return "r'|r'|";
    case Regressor::v_abs_r:
      return "v'|r'|";
    case Regressor::r_abs_v:
      return "r'|v'|";
    case Regressor::phi:
      return "phi";
    case Regressor::phi_abs_phi:
      return "phi|phi|";
    case Regressor::v_phi:
      return "v'phi";
    case Regressor::u:
      return "u'";
    case Regressor::vdot:
      return "vdot'";
    case Regressor::rdot:
      return "rdot'";
    case Regressor::one:
      return "1";
  }
  return "?";
}

std::string_view regressor_suffix(Regressor r) {
  switch (r) {
    case Regressor::v:
      return "v";
    case Regressor::r:
      return "r";
    case Regressor::v_abs_v:
      return "vav";
    case Regressor::r_abs_r:
      return "rar";
    case Regressor::v_abs_r:
      return "var";
    case Regressor::r_abs_v:
      return "rav";
    case Regressor::phi:
      return "phi";
    case Regressor::phi_abs_phi:
      return "phiaphi";
    case Regressor::v_phi:
      return "vphi";
    case Regressor::u:
      return "u";
    case Regressor::vdot:
      return "vdot";
    case Regressor::rdot:
      return "rdot";
    case Regressor::one:
      return "0";
  }
  return "?";
}

bool is_acceleration(Regressor r) { return r == Regressor::vdot || r == Regressor::rdot; }

std::string canonical_name(CorrectionDof d, Regressor r) {
  return std::string(dof_name(d)) + "_" + std::string(regressor_suffix(r));
}

const std::vector<std::string>& correction_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (auto d : kDofs)
      for (auto r : kRegressors) n.push_back(canonical_name(d, r));
    return n;
  }();
  return names;
}

std::optional<CorrectionTerm> find_term(std::string_view name, double value) {
  for (auto d : kDofs)
    for (auto r : kRegressors)
      if (canonical_name(d, r) == name) return CorrectionTerm{d, r, value};
  return std::nullopt;
}

CorrectionTerm parse_term(std::string_view name, double value, const std::string& where) {
  if (auto t = find_term(name, value)) return *t;
  throw InputError(where,
                   "unknown correction term \"" + std::string(name) + "\": " + valid_names_hint());
}

double regressor_value(Regressor r, double v_p, double r_p, double phi, double u_p, double vdot_p,
                       double rdot_p) {
  switch (r) {
    case Regressor::v:
      return v_p;
    case Regressor::r:
      return r_p;
    case Regressor::v_abs_v:
      return v_p * std::abs(v_p);
    case Regressor::r_abs_r:
      return r_p * std::abs(r_p);
    case Regressor::v_abs_r:
      return v_p * std::abs(r_p);
    case Regressor::r_abs_v:
      return r_p * std::abs(v_p);
    case Regressor::phi:
      return phi;
    case Regressor::phi_abs_phi:
      return phi * std::abs(phi);
    case Regressor::v_phi:
      return v_p * phi;
    case Regressor::u:
      return u_p;
    case Regressor::vdot:
      return vdot_p;
    case Regressor::rdot:
      return rdot_p;
    case Regressor::one:
      return 1;
  }
  return 0;
}

CorrectionsConfig parse_corrections_config(JsonReader& r) {
  CorrectionsConfig cfg;
  if (!r.ok()) return cfg;
  const std::string speed = r.choice_or("speed", "instantaneous", {"instantaneous", "reference"});
  cfg.speed = speed == "reference" ? SpeedBasis::reference : SpeedBasis::instantaneous;
  if (r.has("terms")) cfg.terms = read_terms(r.raw("terms"), r.path_of("terms"), r.issues());
  cfg.file = r.string_or("file", "");
  cfg.form_factor_k_delta = r.number_or("form_factor_k_delta", 0.0, {.min = -1, .max = 1});
  r.reject_unknown();
  return cfg;
}

CorrectionsFile load_corrections_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the corrections file");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = parse_json_text(text.str(), path.string());
  InputIssues issues;
  const std::string where = path.string() + ": ";
  JsonReader r(j, where, issues);
  CorrectionsFile f;
  if (r.ok()) {
    r.string_or("description", "");
    if (r.has("terms"))
      f.terms = read_terms(r.raw("terms"), r.path_of("terms"), issues);
    else
      issues.add(r.path_of("terms"), "missing required list of terms");
    f.form_factor_k_delta = r.number_or("form_factor_k_delta", 0.0, {.min = -1, .max = 1});
    r.number_or("form_factor_k_delta_stderr", 0.0, {.min = 0});
    r.reject_unknown();
  }
  issues.throw_if_any();
  return f;
}

nlohmann::json corrections_json(const CorrectionsFile& f, const std::string& description) {
  nlohmann::json j;
  if (!description.empty()) j["description"] = description;
  j["terms"] = nlohmann::json::array();
  for (const auto& t : f.terms) j["terms"].push_back({{"name", t.name()}, {"value", t.coefficient}});
  if (f.form_factor_k_delta != 0) j["form_factor_k_delta"] = f.form_factor_k_delta;
  return j;
}

void save_corrections_file(const std::filesystem::path& path, const CorrectionsFile& f,
                           const std::string& description) {
  write_file_atomically(path, corrections_json(f, description).dump(2) + "\n");
}

CorrectionsConfig with_file_terms(CorrectionsConfig cfg, const std::filesystem::path& case_dir) {
  if (cfg.file.empty()) return cfg;
  std::filesystem::path p(cfg.file);
  if (p.is_relative()) p = case_dir / p;
  const CorrectionsFile extra = load_corrections_file(p);
  cfg.terms.insert(cfg.terms.end(), extra.terms.begin(), extra.terms.end());
  cfg.form_factor_k_delta += extra.form_factor_k_delta;
  return cfg;
}

Corrections::Corrections(const CorrectionsConfig& cfg, const CraftGeometry& g,
                         const Environment& env)
    : Corrections(cfg, prime_basis(g, env, cfg.speed)) {}

Corrections::Corrections(const CorrectionsConfig& cfg, const PrimeBasis& basis) : basis_(basis) {
  basis_.speed = cfg.speed;
  // Sum duplicates so that each (force, regressor) is evaluated once.
  std::map<std::pair<int, int>, double> sums;
  for (const auto& t : cfg.terms)
    sums[{static_cast<int>(t.dof), static_cast<int>(t.regressor)}] += t.coefficient;
  const double L = basis_.L_m;
  for (const auto& [key, c] : sums) {
    const CorrectionTerm t{static_cast<CorrectionDof>(key.first),
                           static_cast<Regressor>(key.second), c};
    if (is_acceleration(t.regressor)) {
      // F_i = scale_i L^k c xdot  ->  A(i, j) = -scale_i L^k c  (k = 1 for vdot', 2 for rdot')
      const int col = t.regressor == Regressor::vdot ? 1 : 5;
      const double k = dof_scale(t.dof, basis_) * (t.regressor == Regressor::vdot ? L : L * L) * c;
      added_mass_(dof_row(t.dof), col) -= k;
    } else {
      force_terms_.push_back(t);
    }
  }
}

Wrench Corrections::term_wrench(const CorrectionTerm& t, const PrimeBasis& b,
                                const ForceInput& in) {
  Wrench w;
  if (is_acceleration(t.regressor)) return w;
  const double U = b.speed_of(in);
  const double value =
      dof_scale(t.dof, b) * t.coefficient * u2_times_regressor(t.regressor, U, b.L_m, *in.state);
  switch (t.dof) {
    case CorrectionDof::X:
      w.force_b.x() = value;
      break;
    case CorrectionDof::Y:
      w.force_b.y() = value;
      break;
    case CorrectionDof::K:
      w.moment_b.x() = value;
      break;
    case CorrectionDof::N:
      w.moment_b.z() = value;
      break;
  }
  return w;
}

Wrench Corrections::evaluate(const ForceInput& in, ForceWorkspace*) const {
  Wrench total;
  for (const auto& t : force_terms_) total += term_wrench(t, basis_, in);
  return total;
}

}  // namespace broach

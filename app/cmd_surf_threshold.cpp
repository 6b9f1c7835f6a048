// broach surf-threshold: surf-riding thresholds of the 1-DOF surge model
// (docs/surf-threshold.md): saddle-node, heteroclinic (shooting) and Melnikov, for a case's
// craft over lambda/L x H/lambda, or for a surge model given as JSON.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "solver/core/text.hpp"
#include "app/commands.hpp"
#include "sweep/scheduler.hpp"
#include "solver/core/input_error.hpp"
#include "solver/output_file.hpp"
#include "solver/surge/craft_surge.hpp"

namespace broach::app {
namespace {
// "1.0,1.2" or ranges "from:to:n" (n points, ends included), mixed.
std::vector<double> expand(const std::vector<std::string>& items, const std::string& opt, InputIssues& is) {
  std::vector<double> v;
  for (const auto& s : items) {
    const std::string_view t = s;
    const auto c1 = t.find(':'), c2 = c1 == t.npos ? t.npos : t.find(':', c1 + 1);
    if (c1 == t.npos) {
      if (const auto x = parse_finite(t)) {
        v.push_back(*x);
        continue;
      }
    } else if (c2 != t.npos) {
      const auto a = parse_finite(t.substr(0, c1)), b = parse_finite(t.substr(c1 + 1, c2 - c1 - 1));
      const auto n = parse_finite(t.substr(c2 + 1));
      if (a && b && n && *n >= 1 && *n <= std::numeric_limits<int>::max() && *n == std::floor(*n)) {
        const int count = static_cast<int>(*n);
        for (int i = 0; i < count; ++i) v.push_back(count == 1 ? *a : *a + (*b - *a) * i / (count - 1));
        continue;
      }
    }
    is.add(opt, "expected numbers or ranges from:to:n, got '" + s + "'");
  }
  return v;
}

nlohmann::json point_json(const surge::ThresholdPoint& p) { return {{"n", p.n}, {"Fr", p.Fr}}; }
nlohmann::json thresholds_json(const surge::SurgeThresholds& t) {
  return {{"saddle_node", point_json(t.saddle_node)},
          {"heteroclinic", point_json(t.heteroclinic)},
          {"melnikov", point_json(t.melnikov)}};
}

void print_table_header() {
  std::cout << "  lambda/L   H/lambda       f_N   Fr_c    Fr_sn   Fr_het   Fr_mel     n_sn    n_het    n_mel  xi/lambda_het\n";
}
void print_row(double lr, double s, double f, const surge::SurgeThresholds& t) {
  std::cout << std::fixed << std::setprecision(3) << std::setw(10) << lr << std::setw(11) << s << std::setw(10)
            << std::setprecision(0) << f << std::setprecision(4) << std::setw(7) << t.Fr_celerity << std::setw(9)
            << t.saddle_node.Fr << std::setw(9) << t.heteroclinic.Fr << std::setw(9) << t.melnikov.Fr
            << std::setprecision(3) << std::setw(9) << t.saddle_node.n << std::setw(9) << t.heteroclinic.n
            << std::setw(9) << t.melnikov.n << std::setw(15) << t.heteroclinic.xi_over_lambda_stable << "\n";
}
}  // namespace

void add_surf_threshold_command(CLI::App& app) {
  struct Opts {
    std::string case_file, surge_model, variant = "bare", resistance = "calm-equilibrium", csv, bem_cache;
    std::vector<std::string> lol, hol;
    bool json = false, force = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "surf-threshold",
      "Surf-riding thresholds of the 1-DOF surge model (m + m_x) du/dt = T(u; n) - R(u) - f sin(k xi):\n"
      "saddle-node (equilibria appear), heteroclinic (exact, by shooting the saddle's unstable\n"
      "manifold) and Melnikov (Maki et al. 2010), each as the setting n and the Froude number of\n"
      "the calm-water speed at n. From a case's craft over --lambda-over-L x --H-over-lambda, or\n"
      "from --surge-model FILE.json. See docs/surf-threshold.md.");
  cmd->add_option("case", o->case_file, "case JSON file (e.g. cases/knrm-concept2/case.json)");
  cmd->add_option("--surge-model", o->surge_model,
                  "surge model JSON: mass_kg, added_mass_kg, length_m, resistance_coeffs, thrust_coeffs, "
                  "wave_force_amplitude_N, wavelength_m, g");
  cmd->add_option("--lambda-over-L", o->lol, "wave length ratios: values and/or ranges from:to:n")->delimiter(',');
  cmd->add_option("--H-over-lambda", o->hol, "wave steepnesses: values and/or ranges from:to:n")->delimiter(',');
  cmd->add_option("--variant", o->variant, "hull variant (default bare)");
  cmd->add_option("--resistance", o->resistance,
                  "R(u) of a case: calm-equilibrium (default: broach's calm-water balance, all models) or "
                  "resistance-model (the resistance model alone)")
      ->check(CLI::IsMember({"calm-equilibrium", "resistance-model"}));
  cmd->add_option("--csv", o->csv,
                  "also write the threshold lines of a case as CSV to this file (an existing file "
                  "is kept unless --force)");
  cmd->add_flag("--force", o->force, "replace an existing --csv file");
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->add_flag("--json", o->json,
                "JSON: {saddle_node: {n, Fr}, heteroclinic: {n, Fr}, melnikov: {n, Fr}}; an array of these "
                "(with lambda_over_L, H_over_lambda) for several wave conditions");
  cmd->callback([o] {
    InputIssues is;
    const bool from_case = !o->case_file.empty();
    if (from_case == !o->surge_model.empty())
      is.add("case", "give either a case file or --surge-model FILE.json (exactly one)");
    std::vector<double> lol, hol;
    if (from_case) {
      lol = expand(o->lol, "--lambda-over-L", is);
      hol = expand(o->hol, "--H-over-lambda", is);
      if (lol.empty()) is.add("--lambda-over-L", "at least one wave length ratio is needed with a case");
      if (hol.empty()) is.add("--H-over-lambda", "at least one steepness is needed with a case");
      for (double v : lol)
        if (!(v > 0)) is.add("--lambda-over-L", "wave length ratio must be > 0 (non-positive wavelength), got " + std::to_string(v));
      for (double v : hol)
        if (!(v > 0 && v < 0.142)) is.add("--H-over-lambda", "steepness must be in (0, 0.142), got " + std::to_string(v));
      if (!o->csv.empty()) refuse_existing(o->csv, "--csv", o->force, is);
    } else if (!o->lol.empty() || !o->hol.empty()) {
      is.add("--surge-model", "--lambda-over-L and --H-over-lambda belong to a case; the surge model has its own wavelength_m and wave_force_amplitude_N");
    }
    is.throw_if_any();
    if (!from_case) {
      const surge::SurgeModel m = surge::read_surge_model(o->surge_model);
      const surge::SurgeThresholds t = surge::surge_thresholds(m);
      if (o->json) {
        std::cout << thresholds_json(t).dump(2) << "\n";
      } else {
        std::cout << "surge model " << o->surge_model << ": M = " << m.M() << " kg, c = " << t.celerity_mps
                  << " m/s, heteroclinic bracket " << t.heteroclinic_bracket << " (" << t.heteroclinic_evaluations
                  << " shots)\n";
        print_table_header();
        print_row(m.wavelength_m / m.length_m, std::nan(""), m.wave_force_amplitude_N, t);
      }
      return;
    }
    const Case c = load_case(o->case_file);
    c.variant(o->variant, "--variant");
    const BuiltCraft b = build_craft_model(c, o->variant, sweep::cached_build_options(0, o->bem_cache));
    surge::CraftSurgeOptions opt;
    opt.resistance = o->resistance == "resistance-model" ? surge::ResistanceSource::resistance_model
                                                          : surge::ResistanceSource::calm_equilibrium;
    const surge::CraftSurge cs = surge::craft_surge(b, opt);
    const auto pts = surge::threshold_lines(b, cs, lol, hol, opt);
    if (!o->csv.empty())
      write_file_atomically(o->csv, [&](std::ostream& f) { surge::write_threshold_csv(f, pts); });
    InputIssues bad;
    for (const auto& p : pts)
      if (!p.ok) {
        std::ostringstream w;
        w << "lambda/L " << p.lambda_over_L << ", H/lambda " << p.H_over_lambda;
        bad.add(w.str(), p.message);
      }
    bad.throw_if_any();
    if (o->json) {
      if (pts.size() == 1) {
        std::cout << thresholds_json(pts[0].t).dump(2) << "\n";
      } else {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& p : pts) {
          nlohmann::json j = thresholds_json(p.t);
          j["lambda_over_L"] = p.lambda_over_L;
          j["H_over_lambda"] = p.H_over_lambda;
          a.push_back(j);
        }
        std::cout << a.dump(2) << "\n";
      }
      return;
    }
    std::cout << "case " << c.name << ", variant " << o->variant << ": m = " << cs.mass_kg << " kg, m_x = "
              << cs.added_mass_kg << " kg, T = " << cs.tau0 << " n^2 + " << cs.tau1 << " u n + " << cs.tau2
              << " u^2, R(u) from " << o->resistance << " (fit rms " << cs.resistance_fit_rms_N << " N on "
              << cs.u_min_mps << "-" << cs.u_max_mps << " m/s)\n";
    print_table_header();
    for (const auto& p : pts) print_row(p.lambda_over_L, p.H_over_lambda, p.f_N, p.t);
  });
}

}  // namespace broach::app

// broach captive: virtual captive model tests on the solver (paper sections 3-4), written in
// the measured-data format (docs/measured-data.md) so that `broach gap` can read them.
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include "solver/core/text.hpp"
#include "app/commands.hpp"
#include "sweep/scheduler.hpp"
#include "gap/captive.hpp"
#include "solver/output_file.hpp"

namespace broach::app {
namespace {

// NAME=VALUE -> a correction term (or the form factor "k").
struct Injection {
  std::vector<CorrectionTerm> terms;
  double dk = 0;
};
Injection parse_injections(const std::vector<std::string>& list, InputIssues& issues) {
  Injection inj;
  for (const auto& s : list) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      issues.add("--inject", "\"" + s + "\": expected NAME=VALUE (e.g. Y_v=-0.01, or k=0.2 for the form factor)");
      continue;
    }
    const std::string name = s.substr(0, eq);
    const std::optional<double> value = parse_finite(std::string_view(s).substr(eq + 1));
    if (!value) {
      issues.add("--inject", "\"" + s + "\": the value is not a finite number");
      continue;
    }
    const double v = *value;
    if (name == "k") {
      inj.dk += v;
      continue;
    }
    if (auto t = find_term(name, v)) inj.terms.push_back(*t);
    else
      try {
        parse_term(name, v, "--inject");
      } catch (const InputError& e) {
        issues.append(e);
      }
  }
  return inj;
}
}  // namespace

void add_captive_command(CLI::App& app) {
  struct Opts {
    std::string case_file, test, variant, out, bem_cache;
    std::vector<double> Fr, beta, phi, omega;
    double amplitude = std::nan("");
    std::vector<std::string> inject;
    double noise_rel = 0;
    std::uint64_t seed = 1;
    int panels_along = 0;
    bool force = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "captive",
      "Virtual captive model tests on the solver, mirroring the paper's experiments: calm-water\n"
      "resistance, steady drift, static heel at speed, forced sway and yaw oscillation (PMM).\n"
      "Writes the measured-data CSV format (docs/measured-data.md); what a measurement is:\n"
      "docs/model-gap.md.");
  cmd->add_option("case", o->case_file, "case JSON file")->required();
  cmd->add_option("--test", o->test, "calm-water | steady-drift | heel | sway-oscillation | yaw-oscillation")
      ->required();
  cmd->add_option("--variant", o->variant, "hull variant (default: the case's default variant)");
  cmd->add_option("--Fr", o->Fr, "Froude numbers, comma separated")->required()->delimiter(',');
  cmd->add_option("--beta-deg", o->beta, "drift angles, deg (steady-drift; positive: v > 0, moving to starboard)")
      ->delimiter(',');
  cmd->add_option("--phi-deg", o->phi, "heel angles, deg (heel; steady-drift, default 0; starboard down positive)")
      ->delimiter(',');
  cmd->add_option("--omega-rad-s", o->omega, "oscillation frequencies, rad/s")->delimiter(',');
  cmd->add_option("--amplitude", o->amplitude, "oscillation amplitude: m for sway, deg for yaw");
  cmd->add_option("-o,--output", o->out,
                  "output CSV file (name it <test>.csv inside a measured-data folder); an existing "
                  "file is kept unless --force")
      ->required();
  cmd->add_flag("--force", o->force, "replace an existing -o file");
  cmd->add_option("--inject", o->inject, "NAME=VALUE: add a correction term (Y_v, N_vav, ...) or k=dk (form factor)")
      ->take_all();
  cmd->add_option("--noise-rel", o->noise_rel, "measurement noise: this fraction of each quantity's RMS (default 0)");
  cmd->add_option("--seed", o->seed, "seed of the noise generator (std::mt19937_64, default 1)");
  cmd->add_option("--panels-along", o->panels_along, "mesh panels along Lpp (default: the case's)");
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->callback([o] {
    using namespace broach::gap;
    InputIssues issues;
    const auto type = parse_test_type(o->test);
    if (!type) issues.add("--test", "unknown test type \"" + o->test + "\": expected one of " + test_type_list());
    for (double f : o->Fr)
      if (!(f > 0 && f <= 3)) issues.add("--Fr", "Froude number must be in (0, 3], got " + std::to_string(f));
    for (double b : o->beta)
      if (!(std::abs(b) <= 45)) issues.add("--beta-deg", "drift angle must be in [-45, 45], got " + std::to_string(b));
    for (double p : o->phi)
      if (!(std::abs(p) <= 45)) issues.add("--phi-deg", "heel angle must be in [-45, 45], got " + std::to_string(p));
    for (double w : o->omega)
      if (!(w > 0 && w <= 10)) issues.add("--omega-rad-s", "frequency must be in (0, 10], got " + std::to_string(w));
    if (!(o->noise_rel >= 0 && o->noise_rel <= 1))
      issues.add("--noise-rel", "must be in [0, 1], got " + std::to_string(o->noise_rel));
    if (o->panels_along != 0 && (o->panels_along < 4 || o->panels_along > 2000))
      issues.add("--panels-along", "must be in [4, 2000]");
    if (type == TestType::steady_drift && o->beta.empty()) issues.add("--beta-deg", "required by a steady-drift test");
    if (type == TestType::heel && o->phi.empty()) issues.add("--phi-deg", "required by a heel test");
    if (type && is_oscillation(*type)) {
      if (o->omega.empty()) issues.add("--omega-rad-s", "required by an oscillation test");
      if (!(o->amplitude > 0)) issues.add("--amplitude", "required by an oscillation test, > 0");
    }
    const Injection inj = parse_injections(o->inject, issues);
    refuse_existing(o->out, "-o", o->force, issues);
    issues.throw_if_any();
    const Case c = load_case(o->case_file);
    const std::string variant = o->variant.empty() ? c.default_variant : o->variant;
    c.variant(variant, "--variant");

    TestTable t;
    t.type = *type;
    auto add = [&](std::vector<double> in) { t.points.push_back({std::move(in), {}, {}, 0}); };
    const std::vector<double> phis = o->phi.empty() ? std::vector<double>{0.0} : o->phi;
    for (double Fr : o->Fr) switch (*type) {
        case TestType::calm_water: add({Fr}); break;
        case TestType::steady_drift:
          for (double p : phis)
            for (double b : o->beta) add({Fr, b, p});
          break;
        case TestType::heel:
          for (double p : o->phi) add({Fr, p});
          break;
        default:
          for (double w : o->omega) add({Fr, w, o->amplitude});
      }
    CaptiveRig rig(c, variant, sweep::cached_build_options(o->panels_along, o->bem_cache));
    rig.set_extra_terms(inj.terms);
    rig.set_form_factor_delta(inj.dk);
    TestTable m = rig.measure_table(t);
    std::ostringstream head;
    head << "broach captive " << test_name(*type) << ": case " << c.name << " (" << o->case_file << "), variant "
         << variant << ", panels_along " << (o->panels_along ? o->panels_along : c.mesh.panels_along);
    m.comments.push_back(head.str());
    std::string injected;
    for (const auto& s : o->inject) injected += (injected.empty() ? "" : " ") + s;
    m.comments.push_back("injected: " + (injected.empty() ? std::string("none") : injected));
    std::ostringstream noise;
    noise << "noise: rel " << o->noise_rel << " of each quantity's RMS, Box-Muller normal from std::mt19937_64 seed "
          << o->seed;
    m.comments.push_back(noise.str());
    if (o->noise_rel > 0) add_noise(m, o->noise_rel, o->seed);
    write_test_table(o->out, m, o->noise_rel > 0);
    std::cout << "wrote " << m.points.size() << " " << test_name(*type) << " points to " << o->out << "\n";
  });
}

}  // namespace broach::app

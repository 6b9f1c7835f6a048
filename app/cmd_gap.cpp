// broach gap: the model-gap workflow (paper section 4; docs/model-gap.md).
// Reproduces measured captive tests with the current model, names the missing effect from
// the effect library when the data support it, writes it as a corrections file beside the
// case, and reports the gap before and after (on the fitted and on held-out test types).
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "gap/gap_report.hpp"
#include "sweep/scheduler.hpp"
#include "solver/child_process.hpp"
#include "solver/output_file.hpp"

namespace broach::app {
namespace fs = std::filesystem;

void add_gap_command(CLI::App& app) {
  struct Opts {
    std::string case_file, measured, out, variant, corrections, plot_script, bem_cache;
    std::vector<std::string> holdout, effects;
    bool json = false, no_plots = false, force = false;
    int panels_along = 0;
    double unc_rel = 0.02, min_delta_chi2 = 25;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "gap",
      "Model-gap workflow: reproduce the measured tests of DIR (docs/measured-data.md) with the\n"
      "current model, find where they disagree, name the missing effect from the effect library\n"
      "by weighted least squares and BIC with a significance requirement, write it as a\n"
      "corrections file beside the case, and report the gap before and after (docs/model-gap.md).");
  cmd->add_option("case", o->case_file, "case JSON file")->required();
  cmd->add_option("--measured", o->measured, "folder of measured-data CSV files")->required();
  cmd->add_option("--out", o->out, "output folder: report.md, gap.json, points.csv, PNG plots")->required();
  cmd->add_option("--holdout", o->holdout, "test types left out of the fit, comma separated")->delimiter(',');
  cmd->add_option("--variant", o->variant, "hull variant (default: the case's default variant)");
  cmd->add_option("--panels-along", o->panels_along, "mesh panels along Lpp (default: the case's)");
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->add_option("--corrections-out", o->corrections,
                  "where the corrections file goes (default: corrections.json beside the case); "
                  "an existing file is kept unless --force");
  cmd->add_flag("--force", o->force, "replace an existing corrections file");
  cmd->add_option("--effects", o->effects, "restrict the effect library to these, comma separated")->delimiter(',');
  cmd->add_option("--unc-rel", o->unc_rel, "default uncertainty where a file has no *_unc column: this fraction "
                                           "of the quantity's RMS (default 0.02)");
  cmd->add_option("--min-delta-chi2", o->min_delta_chi2, "chi^2 drop an effect must bring to be named (default 25)");
  cmd->add_option(
      "--plot-script", o->plot_script,
      "the plotting script (default: scripts/plot_gap.py found from broach's own location, "
      "never from the working folder; docs/cli.md)");
  cmd->add_flag("--no-plots", o->no_plots, "skip the PNG plots");
  cmd->add_flag("--json", o->json, "print the JSON summary on stdout");
  cmd->callback([o] {
    using namespace broach::gap;
    InputIssues issues;
    GapOptions opt;
    for (const auto& h : o->holdout) {
      if (auto t = parse_test_type(h)) opt.holdout.push_back(*t);
      else issues.add("--holdout", "unknown test type \"" + h + "\": expected one of " + test_type_list());
    }
    for (const auto& e : o->effects) {
      if (find_effect(e)) opt.effects.push_back(e);
      else {
        std::string names;
        for (const auto& x : effect_library()) names += (names.empty() ? "" : ", ") + x.name;
        issues.add("--effects", "unknown effect \"" + e + "\": expected one of " + names);
      }
    }
    if (!(o->unc_rel > 0 && o->unc_rel < 1)) issues.add("--unc-rel", "must be in (0, 1)");
    if (!(o->min_delta_chi2 >= 0)) issues.add("--min-delta-chi2", "must be >= 0");
    if (o->panels_along != 0 && (o->panels_along < 4 || o->panels_along > 2000))
      issues.add("--panels-along", "must be in [4, 2000]");
    const fs::path corr = o->corrections.empty()
                              ? fs::path(o->case_file).parent_path() / "corrections.json"
                              : fs::path(o->corrections);
    // Checked before any work: the workflow may name no effect, but a file it could
    // replace is never put at risk without --force.
    refuse_existing(
        corr, o->corrections.empty() ? "corrections.json beside the case" : "--corrections-out",
        o->force, issues);
    issues.throw_if_any();
    opt.default_unc_rel = o->unc_rel;
    opt.min_delta_chi2 = o->min_delta_chi2;
    std::vector<TestTable> measured = read_measured_dir(o->measured);  // InputError: exit 2
    {
      InputIssues h;
      for (auto t : opt.holdout)
        if (std::none_of(measured.begin(), measured.end(), [&](const TestTable& m) { return m.type == t; }))
          h.add("--holdout", "no " + std::string(test_name(t)) + ".csv in " + o->measured);
      if (std::all_of(measured.begin(), measured.end(), [&](const TestTable& m) {
            return std::find(opt.holdout.begin(), opt.holdout.end(), m.type) != opt.holdout.end();
          }))
        h.add("--holdout", "every measured test type is held out: nothing left to fit");
      h.throw_if_any();
    }
    const Case c = load_case(o->case_file);
    const std::string variant = o->variant.empty() ? c.default_variant : o->variant;
    c.variant(variant, "--variant");
    CaptiveRig rig(c, variant, sweep::cached_build_options(o->panels_along, o->bem_cache));
    const GapResult r = run_gap(rig, measured, opt);

    if (!r.effects.empty()) {
      std::string names;
      for (const auto& e : r.effects) names += (names.empty() ? "" : ", ") + e.name;
      save_gap_corrections(r, corr, "broach gap: " + names + " fitted to " + o->measured + " (case " + c.name +
                                        ", variant " + variant + ")");
    }
    fs::path script = o->plot_script;
    if (script.empty()) script = find_script("plot_gap.py").value_or(fs::path());
    if (o->no_plots) script.clear();
    const fs::path md = write_gap_report(r, o->out, c.name + " (" + variant + ")", corr, script);
    if (o->json) {
      std::cout << gap_json(r).dump(2) << "\n";
      return;
    }
    std::cout << "gap (fitted tests): " << r.gap_before.g << " -> " << r.gap_after.g << "\n";
    if (r.heldout_before.n) std::cout << "gap (held out):     " << r.heldout_before.g << " -> " << r.heldout_after.g << "\n";
    if (r.effects.empty()) std::cout << "named effects: none (the data support no candidate)\n";
    for (const auto& e : r.effects) {
      std::cout << "named effect: " << e.name << "\n";
      for (const auto& p : e.parameters) std::cout << "  " << p.name << " = " << p.value << " +- " << p.stderr << "\n";
    }
    if (!r.effects.empty()) std::cout << "corrections file: " << corr.string() << "\n";
    std::cout << "report: " << md.string() << "\n";
  });
}

}  // namespace broach::app

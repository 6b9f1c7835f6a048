// broach maps: Figure 11–16-style regime maps of a sweep (numbers here, drawing by
// scripts/plot_maps.py), and the regime boundaries as numbers.
#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.hpp"
#include "sweep/scheduler.hpp"
#include "postproc/maps.hpp"
#include "postproc/plot_runner.hpp"
#include "solver/core/input_error.hpp"
#include "solver/surge/craft_surge.hpp"

namespace broach::app {
namespace {

/// The craft's own surf-riding thresholds (1-DOF surge model, docs/surf-threshold.md) on
/// every following-seas plane of the sweep, from the case the sweep ran (the store's copy
/// of its text; files it names resolve from where it was). postproc cannot call the
/// solver, so they go in as "threshold" curves. `note` says what was drawn or skipped.
std::vector<postproc::ReferenceCurve> craft_threshold_curves(const postproc::SweepOutcomes& s,
                                                             const std::string& bem_cache, std::string& note) {
  std::vector<postproc::Plane> planes;
  for (const postproc::Plane& p : postproc::map_planes(s.cells))
    if (p.heading_deg == 0) planes.push_back(p);
  if (planes.empty()) {
    note = "no following-seas (heading 0) map in this sweep";
    return {};
  }
  Case c;
  try {
    InputIssues issues;
    c = parse_case(nlohmann::json::parse(s.header.case_text), issues);
    issues.throw_if_any();
  } catch (const std::exception& e) {
    note = std::string("the store's case cannot be read (") + e.what() + ")";
    return {};
  }
  c.source = s.header.case_path;
  int panels_along = 0;  // the craft the runs used: the sweep's mesh resolution
  try {
    panels_along = nlohmann::json::parse(s.header.spec_canonical).at("run").value("panels_along", 0);
  } catch (const std::exception&) {
  }
  const BuildOptions build = sweep::cached_build_options(panels_along, bem_cache);
  std::vector<postproc::ReferenceCurve> curves;
  std::map<std::string, std::pair<BuiltCraft, surge::CraftSurge>> crafts;
  std::size_t drawn = 0;
  std::ostringstream skipped;
  for (const postproc::Plane& p : planes) {
    try {
      auto it = crafts.find(p.variant);
      if (it == crafts.end()) {
        BuiltCraft b = build_craft_model(c, p.variant, build);
        surge::CraftSurge cs = surge::craft_surge(b);
        it = crafts.emplace(p.variant, std::make_pair(std::move(b), std::move(cs))).first;
      }
      const auto& [b, cs] = it->second;
      // The plane's own grid values (for the distances) and a finer grid (for the drawing).
      std::vector<double> xs = p.x_values;
      const double lo = xs.front(), hi = xs.back();
      for (int i = 0; i <= 20 && hi > lo; ++i) xs.push_back(lo + (hi - lo) * i / 20.0);
      std::sort(xs.begin(), xs.end());
      xs.erase(std::unique(xs.begin(), xs.end(),
                           [](double a, double b) { return std::abs(a - b) < 1e-9; }),
               xs.end());
      const bool along_lambda = p.axis == postproc::PlaneAxis::lambda_over_L;
      const std::vector<double> fixed = {p.fixed};
      const auto pts = along_lambda ? surge::threshold_lines(b, cs, xs, fixed)
                                    : surge::threshold_lines(b, cs, fixed, xs);
      postproc::ReferenceCurve het, mel;
      het.name = "heteroclinic threshold (1-DOF surge)";
      mel.name = "Melnikov threshold (1-DOF surge)";
      for (auto* k : {&het, &mel}) {
        k->axis = p.axis;
        k->fixed = p.fixed;
        k->map = "surf";
        k->variant = p.variant;
        k->heading_deg = 0.0;
        k->line_kind = "threshold";
      }
      for (const auto& q : pts) {
        if (!q.ok) continue;
        const double x = along_lambda ? q.lambda_over_L : q.H_over_lambda;
        het.x.push_back(x);
        het.Fr.push_back(q.t.heteroclinic.Fr);
        mel.x.push_back(x);
        mel.Fr.push_back(q.t.melnikov.Fr);
      }
      if (het.x.empty()) {
        skipped << " " << p.tag() << " (no threshold at any point: " << pts.front().message << ")";
        continue;
      }
      curves.push_back(std::move(het));
      curves.push_back(std::move(mel));
      ++drawn;
    } catch (const std::exception& e) {
      skipped << " " << p.tag() << " (" << e.what() << ")";
    }
  }
  note = "drawn on " + std::to_string(drawn) + " of " + std::to_string(planes.size()) +
         " following-seas planes";
  if (!skipped.str().empty()) note += "; skipped:" + skipped.str();
  return curves;
}

}  // namespace

/// Draws the figures of an index with matplotlib; exit 1 if the script fails.
void draw_figures(const std::filesystem::path& index, const nlohmann::json& idx) {
  const int rc = postproc::run_plot_script(index);
  if (rc != 0) {
    std::cerr << "broach: error: " << postproc::plot_script().string() << " failed (exit " << rc
              << "); the CSV files and " << index.string() << " are written\n";
    throw CommandExit{1};
  }
  std::cout << "Figures (PNG and SVG) in " << index.parent_path().string() << ":\n";
  for (const auto& f : idx["figures"]) std::cout << "  " << f["name"].get<std::string>() << "\n";
}

void add_maps_command(CLI::App& app) {
  struct Opts {
    std::string store, out, reference, thresholds = "auto", bem_cache;
    bool no_plots = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "maps",
      "Regime maps of a sweep as in the paper's Figures 11-16: labels on (Fr, lambda/L) at each "
      "H/lambda\n"
      "and on (Fr, H/lambda) at each lambda/L, per variant and heading; the U0 = c line; contours "
      "of the\n"
      "maximum heading deviation; the mean-speed surfaces of Figures 13-14; boundaries as "
      "numbers.\n"
      "Writes CSV files and figures.json, then PNG and SVG by scripts/plot_maps.py.");
  cmd->add_option("results", o->store, "sweep results (HDF5)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("--reference-boundaries", o->reference,
                  "CSV of reference boundaries to draw (curve,axis,fixed,x,Fr[,map]; docs/maps.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--thresholds", o->thresholds,
                  "auto (default): draw the craft's analytical surf-riding thresholds (1-DOF surge "
                  "model, as broach surf-threshold) on the heading-0 maps and report their distance "
                  "to the simulated capture boundary; off: skip them")
      ->check(CLI::IsMember({"auto", "off"}));
  cmd->add_flag("--no-plots", o->no_plots, "write the numbers only (no matplotlib)");
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->callback([o] {
    std::vector<postproc::ReferenceCurve> ref;
    if (!o->reference.empty()) ref = postproc::read_reference_curves(o->reference);
    postproc::SweepOutcomes s;
    try {
      s = postproc::load_outcomes(o->store);
    } catch (const sweep::StoreError& e) {
      throw InputError(o->store, e.what());
    }
    std::string threshold_note = "off (--thresholds off)";
    if (o->thresholds == "auto") {
      auto th = craft_threshold_curves(s, o->bem_cache, threshold_note);
      ref.insert(ref.end(), std::make_move_iterator(th.begin()), std::make_move_iterator(th.end()));
    }
    const postproc::MapsResult r = postproc::write_maps(s, o->out, ref);
    std::map<std::string, int> surf, broach;
    std::size_t labelled = 0;
    for (const auto& c : s.cells) {
      if (!c.labelled) continue;
      ++labelled;
      ++surf[c.surf];
      if (c.point.heading_deg != 0) ++broach[c.broach];
    }
    std::cout << o->store << ": " << s.cells.size() << " runs, " << labelled << " labelled ("
              << (s.from_store ? "labels from the store" : "classified now, in memory")
              << ")\n  surf:";
    for (const auto& [k, n] : surf) std::cout << " " << k << " " << n;
    std::cout << "\n  broach (headings != 0):";
    for (const auto& [k, n] : broach) std::cout << " " << k << " " << n;
    std::cout << "\n";
    postproc::print_boundaries(std::cout, r.lines);
    std::cout << "Surf-riding thresholds of the craft: " << threshold_note << "\n";
    postproc::print_threshold_distances(std::cout, r.threshold_distances);
    std::cout << "Numbers: " << (std::filesystem::path(o->out) / "cells.csv").string() << ", "
              << (std::filesystem::path(o->out) / "boundaries.csv").string();
    for (const auto& f : r.files)  // the boundaries along lambda/L and H/lambda, when written
      if (f.filename().string().rfind("boundaries_along_", 0) == 0) std::cout << ", " << f.filename().string();
    std::cout << ", figures.json\n";
    if (!o->no_plots) draw_figures(std::filesystem::path(o->out) / "figures.json", r.index);
  });
}

}  // namespace broach::app

#include "gap/gap_report.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "solver/child_process.hpp"
#include "solver/core/input_error.hpp"
#include "solver/output_file.hpp"

namespace broach::gap {
namespace fs = std::filesystem;
namespace {
std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}
}  // namespace

nlohmann::json gap_json(const GapResult& r) {
  auto parts = [](const GapMeasure& g) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, p] : g.parts)
      j[k] = {{"g", p.g}, {"n", p.n}, {"mean_z", p.mean_z}, {"trend_slope", p.slope},
              {"trend_t", p.slope_t}, {"abscissa", p.abscissa}};
    return j;
  };
  auto num = [](const GapMeasure& g) -> nlohmann::json {
    if (g.n == 0) return nullptr;
    return g.g;
  };
  nlohmann::json j;
  j["gap_before"] = num(r.gap_before);
  j["gap_after"] = num(r.gap_after);
  j["heldout_before"] = num(r.heldout_before);
  j["heldout_after"] = num(r.heldout_after);
  j["effects"] = nlohmann::json::array();
  for (const auto& e : r.effects) {
    nlohmann::json terms = nlohmann::json::array();
    for (const auto& p : e.parameters) terms.push_back({{"name", p.name}, {"value", p.value}, {"stderr", p.stderr}});
    j["effects"].push_back({{"name", e.name}, {"terms", terms}, {"delta_chi2", e.delta_chi2}});
  }
  j["gap_measure"] = "sqrt(mean z^2), z = (measured - computed)/sigma over the observables";
  j["parts_before"] = parts(r.gap_before);
  j["parts_after"] = parts(r.gap_after);
  j["heldout_parts_before"] = parts(r.heldout_before);
  j["heldout_parts_after"] = parts(r.heldout_after);
  j["observables"] = {{"fitted", r.gap_before.n}, {"heldout", r.heldout_before.n}};
  j["candidates"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.candidates.size() && i < 12; ++i) {
    const auto& c = r.candidates[i];
    j["candidates"].push_back({{"effects", c.effects}, {"parameters", c.parameters}, {"chi2", c.chi2},
                               {"bic", std::isfinite(c.bic) ? nlohmann::json(c.bic) : nlohmann::json(nullptr)},
                               {"admissible", c.admissible}, {"note", c.note}});
  }
  j["notes"] = r.notes;
  if (r.form_factor_delta != 0) j["form_factor_delta"] = r.form_factor_delta;
  return j;
}

void save_gap_corrections(const GapResult& r, const fs::path& file, const std::string& description) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  nlohmann::json j =
      corrections_json(CorrectionsFile{r.correction_terms, r.form_factor_delta}, description);
  // With the standard errors (the format accepts "stderr" per term).
  for (auto& t : j["terms"])
    for (const auto& e : r.effects)
      for (const auto& p : e.parameters)
        if (t.value("name", "") == p.name) t["stderr"] = p.stderr;
  for (const auto& e : r.effects)
    for (const auto& p : e.parameters)
      if (p.name == kFormFactorParameter) j["form_factor_k_delta_stderr"] = p.stderr;
  write_file_atomically(file, j.dump(2) + "\n");
}

fs::path write_gap_report(const GapResult& r, const fs::path& out, const std::string& case_label,
                          const fs::path& corrections_file, const fs::path& plot_script) {
  fs::create_directories(out);
  std::ofstream(out / "gap.json") << gap_json(r).dump(2) << "\n";
  // points.csv: every measured quantity in the file format (amplitudes and phases), with the
  // model before and after: the plots' input.
  {
    std::ofstream p(out / "points.csv");
    p << "test,series,x_name,x,quantity,measured,unc,before,after,heldout\n" << std::setprecision(10);
    for (std::size_t ti = 0; ti < r.measured.size(); ++ti) {
      const TestTable& t = r.measured[ti];
      const auto& cols = value_columns(t.type);
      const std::string xn = abscissa_column(t.type);
      for (std::size_t pi = 0; pi < t.points.size(); ++pi) {
        std::ostringstream series;
        series << "Fr " << std::setprecision(3) << t.input(pi, "Fr");
        if (t.type == TestType::steady_drift && t.input(pi, "phi_deg") != 0)
          series << ", phi " << t.input(pi, "phi_deg") << " deg";
        if (is_oscillation(t.type)) series << ", amplitude " << t.input(pi, "amplitude");
        const bool held = std::any_of(r.observations.begin(), r.observations.end(),
                                      [&](const Observation& o) { return o.table == ti && o.heldout; });
        for (std::size_t j = 0; j < cols.size(); ++j)
          p << test_name(t.type) << ",\"" << series.str() << "\"," << xn << "," << t.input(pi, xn) << "," << cols[j]
            << "," << t.points[pi].values[j] << "," << t.points[pi].unc[j] << "," << r.before[ti].points[pi].values[j]
            << "," << r.after[ti].points[pi].values[j] << "," << (held ? 1 : 0) << "\n";
      }
    }
  }
  std::vector<std::string> pngs;
  if (!plot_script.empty() && fs::exists(plot_script)) {
    const ChildResult plot = run_child(
        {python_interpreter(), plot_script.string(), (out / "points.csv").string(), out.string()},
        {ChildOutput::to_file, out / "plot.log"});
    if (plot.exit_code == 0) {
      for (const auto& e : fs::directory_iterator(out))
        if (e.path().extension() == ".png") pngs.push_back(e.path().filename().string());
      std::sort(pngs.begin(), pngs.end());
      fs::remove(out / "plot.log");
    }
  }
  const fs::path md = out / "report.md";
  std::ofstream m(md);
  m << std::setprecision(4);
  m << "# Model-gap report: " << case_label << "\n\n"
    << "Generated by `broach gap` (method: docs/model-gap.md). Gap measure g = sqrt(mean z^2), "
       "z = (measured - computed)/sigma; g ~ 1 means agreement within the measurement uncertainty.\n\n";
  auto fmt = [](const GapMeasure& g) {
    std::ostringstream s;
    if (g.n == 0) s << "-";
    else s << std::setprecision(4) << g.g << " (" << g.n << " observables)";
    return s.str();
  };
  m << "| | before | after |\n|---|---|---|\n"
    << "| fitted tests | " << fmt(r.gap_before) << " | " << fmt(r.gap_after) << " |\n"
    << "| held-out tests | " << fmt(r.heldout_before) << " | " << fmt(r.heldout_after) << " |\n\n";
  m << "## Named effects\n\n";
  if (r.effects.empty()) m << "None: no candidate effect is supported by the data (criterion in docs/model-gap.md).\n\n";
  for (const auto& e : r.effects) {
    m << "- **" << e.name << "** (chi^2 rises by " << e.delta_chi2 << " without it)\n";
    for (const auto& p : e.parameters) m << "  - " << p.name << " = " << p.value << " +- " << p.stderr << "\n";
  }
  if (!r.effects.empty()) {
    m << "\nWritten to `" << corrections_file.string()
      << "`. Enable it with `\"corrections\": {\"file\": \"" << corrections_file.filename().string()
      << "\"}` in the case (the path is relative to the case folder).\n";
    if (r.form_factor_delta != 0)
      m << "The form-factor change is in the same file as `form_factor_k_delta` = " << r.form_factor_delta
        << ": it is added to the case's `resistance.form_factor_k`.\n";
    m << "\n";
  }
  m << "## Where model and data disagree (per test type and observable)\n\n"
    << "Trend: least-squares slope of z against the test's abscissa, with its t value (|t| > 3: systematic).\n\n"
    << "| test/observable | n | g before | mean z before | trend t before | g after | mean z after |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const GapMeasure* gb : {&r.gap_before, &r.heldout_before}) {
    const GapMeasure& ga = gb == &r.gap_before ? r.gap_after : r.heldout_after;
    for (const auto& [k, p] : gb->parts) {
      const auto& a = ga.parts.at(k);
      m << "| " << k << (gb == &r.heldout_before ? " (held out)" : "") << " | " << p.n << " | " << p.g << " | "
        << p.mean_z << " | " << p.slope_t << " | " << a.g << " | " << a.mean_z << " |\n";
    }
  }
  m << "\n## Candidates compared (best BIC first)\n\n| effects | p | chi^2 | BIC | admissible | note |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.candidates.size() && i < 10; ++i) {
    const auto& c = r.candidates[i];
    m << "| " << (c.effects.empty() ? "(none)" : join(c.effects, " + ")) << " | " << c.parameters << " | " << c.chi2
      << " | " << c.bic << " | " << (c.admissible ? "yes" : "no") << " | " << c.note << " |\n";
  }
  for (const auto& nline : r.notes) m << "\nNote: " << nline << "\n";
  if (!pngs.empty()) {
    m << "\n## Measured, calculated and corrected (as Figure 7)\n\n";
    for (const auto& p : pngs) m << "![" << p << "](" << p << ")\n\n";
  }
  return md;
}

}  // namespace broach::gap

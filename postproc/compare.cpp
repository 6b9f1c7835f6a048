#include "postproc/compare.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>

#include "solver/core/input_error.hpp"

namespace broach::postproc {
namespace fs = std::filesystem;

namespace {

std::string point_key(const Cell& c) {
  return exact_text(c.point.Fr) + "|" + exact_text(c.point.H_over_lambda) + "|" + exact_text(c.point.lambda_over_L) + "|" +
         exact_text(c.point.heading_deg);
}

std::vector<std::string> variants_of(const SweepOutcomes& s) {
  std::vector<std::string> v;
  for (const Cell& c : s.cells)
    if (std::find(v.begin(), v.end(), c.point.variant) == v.end()) v.push_back(c.point.variant);
  return v;
}

std::string join(const std::set<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + exact_text(x);
  return "[" + s + "]";
}
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return "[" + s + "]";
}

std::map<std::string, std::size_t> index_by_point(const SweepOutcomes& s,
                                                  const std::string& variant) {
  std::map<std::string, std::size_t> m;
  for (std::size_t i = 0; i < s.cells.size(); ++i)
    if (s.cells[i].point.variant == variant) m.emplace(point_key(s.cells[i]), i);
  return m;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> variant_pairs(const SweepOutcomes& a,
                                                               const SweepOutcomes& b) {
  const auto va = variants_of(a), vb = variants_of(b);
  if (va.size() == 1 && vb.size() == 1) return {{va[0], vb[0]}};
  std::vector<std::string> sa = va, sb = vb;
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  if (sa != sb)
    throw InputError("variants",
                     "A (" + a.file.string() + ") has variants " + join(va) + ", B (" +
                         b.file.string() + ") has " + join(vb) +
                         ": compare needs one variant in each file, or the same variants in both");
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& v : va) out.emplace_back(v, v);
  return out;
}

void check_same_grid(const SweepOutcomes& a, const SweepOutcomes& b) {
  InputIssues issues;
  const auto pairs = variant_pairs(a, b);
  const auto axes = [](const SweepOutcomes& s, const std::string& v) {
    std::array<std::set<double>, 4> ax;
    for (const Cell& c : s.cells) {
      if (c.point.variant != v) continue;
      ax[0].insert(c.point.Fr);
      ax[1].insert(c.point.H_over_lambda);
      ax[2].insert(c.point.lambda_over_L);
      ax[3].insert(c.point.heading_deg);
    }
    return ax;
  };
  const char* names[] = {"Fr", "H_over_lambda", "lambda_over_L", "heading_deg"};
  for (const auto& [va, vb] : pairs) {
    const std::string where = "grid (A " + va + " vs B " + vb + ")";
    const auto xa = axes(a, va), xb = axes(b, vb);
    bool axes_differ = false;
    for (int i = 0; i < 4; ++i) {
      if (xa[i] == xb[i]) continue;
      axes_differ = true;
      issues.add(where,
                 std::string(names[i]) + ": A has " + join(xa[i]) + ", B has " + join(xb[i]));
    }
    if (axes_differ) continue;
    const auto ia = index_by_point(a, va), ib = index_by_point(b, vb);
    std::size_t only_a = 0, only_b = 0;
    for (const auto& [k, i] : ia) only_a += ib.count(k) ? 0 : 1;
    for (const auto& [k, i] : ib) only_b += ia.count(k) ? 0 : 1;
    if (only_a || only_b)
      issues.add(where, "the axes agree but " + std::to_string(only_a) +
                            " points of A are not in B and " + std::to_string(only_b) +
                            " points of B are not in A");
  }
  if (!issues.empty()) {
    issues.add(
        "compare",
        "A and B must be sweeps over the same grid (same Fr, H/lambda, lambda/L and headings)");
    issues.throw_if_any();
  }
}

CompareResult compare_sweeps(const SweepOutcomes& a, const SweepOutcomes& b,
                             const BoundaryThresholds& t) {
  CompareResult r;
  const auto pairs = variant_pairs(a, b);
  for (const auto& [va, vb] : pairs) {
    const auto ib = index_by_point(b, vb);
    for (std::size_t i = 0; i < a.cells.size(); ++i) {
      const Cell& ca = a.cells[i];
      if (ca.point.variant != va) continue;
      const auto it = ib.find(point_key(ca));
      if (it == ib.end()) continue;
      const Cell& cb = b.cells[it->second];
      CellPair p{i, it->second};
      p.surf_changed = regime(ca, LabelKind::surf) != regime(cb, LabelKind::surf);
      p.broach_changed = regime(ca, LabelKind::broach) != regime(cb, LabelKind::broach);
      r.pairs.push_back(p);
    }
    // Boundary shifts: line by line, transition (from → to, k-th occurrence) by transition.
    const auto la = grid_lines(a.cells, t), lb = grid_lines(b.cells, t);
    std::map<std::string, const GridLine*> lines_b;
    const auto line_key = [](const GridLine& g) {
      return exact_text(g.fixed.heading_deg) + "|" + exact_text(g.fixed.H_over_lambda) + "|" + exact_text(g.fixed.lambda_over_L);
    };
    for (const auto& g : lb)
      if (g.fixed.variant == vb) lines_b[line_key(g)] = &g;
    for (const auto& ga : la) {
      if (ga.fixed.variant != va) continue;
      const auto it = lines_b.find(line_key(ga));
      if (it == lines_b.end()) continue;
      const GridLine& gb = *it->second;
      // Transitions of the same kind (from → to) in A and B are paired nearest in Fr first
      // (a line may cross the same transition twice); the rest are only in A or only in B.
      using TKey = std::tuple<int, std::string, std::string>;
      std::map<TKey, std::pair<std::vector<const Boundary*>, std::vector<const Boundary*>>> by;
      for (const Boundary& bd : ga.boundaries)
        by[{static_cast<int>(bd.kind), bd.from, bd.to}].first.push_back(&bd);
      for (const Boundary& bd : gb.boundaries)
        by[{static_cast<int>(bd.kind), bd.from, bd.to}].second.push_back(&bd);
      std::vector<BoundaryShift> line_shifts;
      for (const auto& [key, lists] : by) {
        const auto& [la_, lb_] = lists;
        std::vector<bool> used_a(la_.size(), false), used_b(lb_.size(), false);
        const auto shift_of = [&](const Boundary* x, const Boundary* y) {
          const Boundary& any = x ? *x : *y;
          BoundaryShift sh;
          sh.line = ga.fixed;
          sh.variant_b = vb;
          sh.kind = any.kind;
          sh.from = any.from;
          sh.to = any.to;
          if (x) {
            sh.Fr_a = x->at;
            sh.rule_a = x->rule;
          }
          if (y) {
            sh.Fr_b = y->at;
            sh.rule_b = y->rule;
          }
          return sh;
        };
        for (;;) {
          std::size_t bi = la_.size(), bj = lb_.size();
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < la_.size(); ++i)
            for (std::size_t j = 0; j < lb_.size(); ++j)
              if (!used_a[i] && !used_b[j] && std::abs(la_[i]->at - lb_[j]->at) < best) {
                best = std::abs(la_[i]->at - lb_[j]->at);
                bi = i;
                bj = j;
              }
          if (bi == la_.size()) break;
          used_a[bi] = used_b[bj] = true;
          line_shifts.push_back(shift_of(la_[bi], lb_[bj]));
        }
        for (std::size_t i = 0; i < la_.size(); ++i)
          if (!used_a[i]) line_shifts.push_back(shift_of(la_[i], nullptr));
        for (std::size_t j = 0; j < lb_.size(); ++j)
          if (!used_b[j]) line_shifts.push_back(shift_of(nullptr, lb_[j]));
      }
      // Per line: surf then broach, each in increasing Fr.
      std::stable_sort(line_shifts.begin(), line_shifts.end(),
                       [](const BoundaryShift& x, const BoundaryShift& y) {
                         const double fx = std::isnan(x.Fr_a) ? x.Fr_b : x.Fr_a,
                                      fy = std::isnan(y.Fr_a) ? y.Fr_b : y.Fr_a;
                         if (x.kind != y.kind) return x.kind < y.kind;
                         return fx < fy;
                       });
      r.shifts.insert(r.shifts.end(), line_shifts.begin(), line_shifts.end());
    }
  }
  return r;
}

CompareResult write_compare(const SweepOutcomes& a, const SweepOutcomes& b, const fs::path& dir,
                            const BoundaryThresholds& t) {
  check_same_grid(a, b);
  CompareResult r = compare_sweeps(a, b, t);
  fs::create_directories(dir);

  const std::vector<std::string> pair_header = {"variant_A",
                                                "variant_B",
                                                "heading_deg",
                                                "Fr",
                                                "H_over_lambda",
                                                "lambda_over_L",
                                                "surf_A",
                                                "surf_B",
                                                "broach_A",
                                                "broach_B",
                                                "changed",
                                                "max_heading_dev_deg_A",
                                                "max_heading_dev_deg_B",
                                                "d_max_heading_dev_deg",
                                                "mean_speed_vs_celerity_pct_A",
                                                "mean_speed_vs_celerity_pct_B",
                                                "d_mean_speed_vs_celerity_pct",
                                                "mean_speed_vs_calm_pct_A",
                                                "mean_speed_vs_calm_pct_B",
                                                "d_mean_speed_vs_calm_pct"};
  const auto pair_row = [&](const CellPair& p) {
    const Cell &x = a.cells[p.a], &y = b.cells[p.b];
    std::string changed = p.surf_changed && p.broach_changed ? "surf+broach"
                          : p.surf_changed                   ? "surf"
                          : p.broach_changed                 ? "broach"
                                                             : "";
    return std::vector<std::string>{
        x.point.variant,
        y.point.variant,
        exact_text(x.point.heading_deg),
        exact_text(x.point.Fr),
        exact_text(x.point.H_over_lambda),
        exact_text(x.point.lambda_over_L),
        regime(x, LabelKind::surf),
        regime(y, LabelKind::surf),
        regime(x, LabelKind::broach),
        regime(y, LabelKind::broach),
        changed,
        field(x.max_heading_dev_deg),
        field(y.max_heading_dev_deg),
        field(y.max_heading_dev_deg - x.max_heading_dev_deg),
        field(x.mean_speed_vs_celerity_pct),
        field(y.mean_speed_vs_celerity_pct),
        field(y.mean_speed_vs_celerity_pct - x.mean_speed_vs_celerity_pct),
        field(x.mean_speed_vs_calm_pct),
        field(y.mean_speed_vs_calm_pct),
        field(y.mean_speed_vs_calm_pct - x.mean_speed_vs_calm_pct)};
  };
  {
    std::vector<std::vector<std::string>> all, changed;
    for (const auto& p : r.pairs) {
      all.push_back(pair_row(p));
      if (p.changed()) changed.push_back(pair_row(p));
    }
    write_csv(dir / "pairs.csv", pair_header, all);
    write_csv(dir / "changed_cells.csv", pair_header, changed);
    r.files.push_back(dir / "pairs.csv");
    r.files.push_back(dir / "changed_cells.csv");
  }
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : r.shifts)
      rows.push_back({s.line.variant, s.variant_b, exact_text(s.line.heading_deg), exact_text(s.line.H_over_lambda),
                      exact_text(s.line.lambda_over_L), name(s.kind), s.from, s.to, field(s.Fr_a),
                      field(s.Fr_b), field(s.shift()), s.rule_a, s.rule_b,
                      std::isnan(s.Fr_a)   ? "only in B"
                      : std::isnan(s.Fr_b) ? "only in A"
                                           : ""});
    write_csv(dir / "boundary_shift.csv",
              {"variant_A", "variant_B", "heading_deg", "H_over_lambda", "lambda_over_L", "kind",
               "from", "to", "Fr_A", "Fr_B", "shift_B_minus_A", "rule_A", "rule_B", "note"},
              rows);
    r.files.push_back(dir / "boundary_shift.csv");
  }

  // Figures: per plane of A (its cells paired with B's), a change map per map kind and
  // difference maps.
  std::map<std::size_t, const CellPair*> pair_of_a;
  for (const auto& p : r.pairs) pair_of_a[p.a] = &p;
  const auto lines_a = grid_lines(a.cells, t), lines_b = grid_lines(b.cells, t);
  nlohmann::json figures = nlohmann::json::array();
  for (const Plane& p : map_planes(a.cells)) {
    const std::string tag = p.tag();
    const std::string plane_csv = "plane_" + tag + ".csv";
    std::string variant_b;
    {
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i : p.cells) {
        const auto it = pair_of_a.find(i);
        if (it == pair_of_a.end()) continue;
        const Cell& ca = a.cells[i];
        variant_b = b.cells[it->second->b].point.variant;
        auto row = pair_row(*it->second);
        row.insert(row.begin() + 6,
                   exact_text(p.axis == PlaneAxis::lambda_over_L ? ca.point.lambda_over_L : ca.point.H_over_lambda));
        row.push_back(it->second->surf_changed ? "1" : "0");
        row.push_back(it->second->broach_changed ? "1" : "0");
        rows.push_back(std::move(row));
      }
      auto header = pair_header;
      header.insert(header.begin() + 6, "x");
      header.push_back("surf_changed");
      header.push_back("broach_changed");
      write_csv(dir / plane_csv, header, rows);
      r.files.push_back(dir / plane_csv);
    }
    Plane pb_ = p;
    pb_.variant = variant_b;
    const Plane& pb = pb_;
    const auto [cx, cFr] = celerity_line(p);
    const auto lines_rows = [&, cx = cx, cFr = cFr](std::optional<LabelKind> kind) {
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i = 0; i < cx.size(); ++i)
        rows.push_back({"U0 = c", "celerity", exact_text(cx[i]), exact_text(cFr[i])});
      if (!kind) return rows;
      for (const auto& [plane, lines, who] :
           {std::tuple{&p, &lines_a, "A"}, std::tuple{&pb, &lines_b, "B"}})
        for (const Polyline& l : plane_boundaries(*plane, *kind, *lines))
          for (std::size_t i = 0; i < l.x.size(); ++i)
            rows.push_back({std::string(who) + ": " + l.name, std::string("boundary_") + who,
                            exact_text(l.x[i]), exact_text(l.Fr[i])});
      return rows;
    };
    const std::vector<std::string> lines_header = {"line", "kind", "x", "Fr"};
    const std::string where = "A " + p.variant + " → B " + variant_b + ", heading " +
                              exact_text(p.heading_deg) + "°, " + p.fixed_text();
    const auto figure = [&](const std::string& fname, const std::string& kind,
                            const std::string& title) {
      nlohmann::json f = plane_figure(p, fname, kind, title, plane_csv);
      f["variant_A"] = p.variant;
      f["variant_B"] = variant_b;
      return f;
    };
    for (LabelKind k : map_kinds(p)) {
      const std::string fname = std::string("change_") + name(k) + "_" + tag;
      nlohmann::json f = figure(fname, "change_map",
                                std::string(k == LabelKind::surf ? "Surf-riding" : "Broaching") +
                                    " regime change: " + where);
      f["label_kind"] = name(k);
      f["regime_A_column"] = std::string(name(k)) + "_A";
      f["regime_B_column"] = std::string(name(k)) + "_B";
      f["changed_column"] = std::string(name(k)) + "_changed";
      write_csv(dir / (fname + "_lines.csv"), lines_header, lines_rows(k));
      r.files.push_back(dir / (fname + "_lines.csv"));
      figures.push_back(f);
    }
    std::vector<std::pair<std::string, std::string>> diffs = {
        {"d_mean_speed_vs_celerity_pct", "Δ mean speed vs celerity, B − A (% of c)"}};
    if (p.heading_deg != 0)
      diffs.insert(diffs.begin(), {"d_max_heading_dev_deg", "Δ max heading deviation, B − A (°)"});
    for (const auto& [metric, label] : diffs) {
      const std::string fname = "diff_" + metric.substr(2) + "_" + tag;
      nlohmann::json f = figure(fname, "diff_map", label + ": " + where);
      f["metric_column"] = metric;
      f["metric_label"] = label;
      write_csv(dir / (fname + "_lines.csv"), lines_header, lines_rows(std::nullopt));
      r.files.push_back(dir / (fname + "_lines.csv"));
      figures.push_back(f);
    }
  }
  nlohmann::json idx;
  idx["format"] = "broach-compare";
  idx["format_version"] = 1;
  idx["source_A"] = fs::absolute(a.file).string();
  idx["source_B"] = fs::absolute(b.file).string();
  idx["categories"] = {{"surf", {"none", "marginal", "surf-riding", "wave-blocking", "overtaking"}},
                       {"broach", {"none", "marginal", "broach"}}};
  idx["figures"] = figures;
  {
    std::ofstream out(dir / "figures.json");
    out << idx.dump(1) << "\n";
    if (!out) throw std::runtime_error("writing " + (dir / "figures.json").string() + " failed");
  }
  r.files.push_back(dir / "figures.json");
  r.index = std::move(idx);
  return r;
}

void print_compare(std::ostream& os, const SweepOutcomes& a, const SweepOutcomes& b,
                   const CompareResult& r) {
  std::size_t changed = 0;
  for (const auto& p : r.pairs) changed += p.changed() ? 1 : 0;
  os << "A: " << a.file.string() << "\nB: " << b.file.string() << "\n"
     << r.pairs.size() << " cells compared, " << changed << " changed regime\n";
  for (const auto& p : r.pairs) {
    if (!p.changed()) continue;
    const Cell &x = a.cells[p.a], &y = b.cells[p.b];
    os << "  heading " << exact_text(x.point.heading_deg) << "  Fr " << exact_text(x.point.Fr) << "  H/λ "
       << exact_text(x.point.H_over_lambda) << "  λ/L " << exact_text(x.point.lambda_over_L) << ":";
    if (p.surf_changed)
      os << "  surf " << regime(x, LabelKind::surf) << " → " << regime(y, LabelKind::surf);
    if (p.broach_changed)
      os << "  broach " << regime(x, LabelKind::broach) << " → " << regime(y, LabelKind::broach);
    os << "\n";
  }
  os << "Boundary shifts (Fr of B − Fr of A):\n";
  for (const auto& s : r.shifts) {
    os << "  " << s.line.variant << "→" << s.variant_b << "  heading " << exact_text(s.line.heading_deg)
       << "  H/λ " << exact_text(s.line.H_over_lambda) << "  λ/L " << exact_text(s.line.lambda_over_L) << "  "
       << name(s.kind) << " " << s.from << " → " << s.to << ": ";
    if (std::isnan(s.Fr_a))
      os << "only in B (Fr " << std::fixed << std::setprecision(4) << s.Fr_b << ")";
    else if (std::isnan(s.Fr_b))
      os << "only in A (Fr " << std::fixed << std::setprecision(4) << s.Fr_a << ")";
    else
      os << std::fixed << std::setprecision(4) << s.Fr_a << " → " << s.Fr_b << " (" << std::showpos
         << s.shift() << std::noshowpos << ")";
    os << std::defaultfloat << "\n";
  }
}

}  // namespace broach::postproc

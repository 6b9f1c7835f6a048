#include "postproc/maps.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "classify/csv_trace.hpp"
#include "solver/core/input_error.hpp"

namespace broach::postproc {
namespace fs = std::filesystem;

const char* name(PlaneAxis axis) {
  return axis == PlaneAxis::lambda_over_L ? "lambda_over_L" : "H_over_lambda";
}


namespace {

std::string safe(const std::string& s) {
  std::string o;
  for (char c : s)
    o +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.') ? c : '_';
  return o.empty() ? "_" : o;
}

double axis_value(const Cell& c, PlaneAxis a) {
  return a == PlaneAxis::lambda_over_L ? c.point.lambda_over_L : c.point.H_over_lambda;
}
double fixed_value(const Cell& c, PlaneAxis a) {
  return a == PlaneAxis::lambda_over_L ? c.point.H_over_lambda : c.point.lambda_over_L;
}

std::string deg_text(double d) { return exact_text(d) + "°"; }

std::string kind_title(LabelKind k) { return k == LabelKind::surf ? "Surf-riding" : "Broaching"; }

const std::vector<std::string> kCellHeader = {"variant",
                                              "heading_deg",
                                              "Fr",
                                              "H_over_lambda",
                                              "lambda_over_L",
                                              "status",
                                              "surf",
                                              "broach",
                                              "broach_side",
                                              "surf_regime",
                                              "broach_regime",
                                              "max_heading_dev_deg",
                                              "broach_time_s",
                                              "mean_speed_vs_celerity_pct",
                                              "mean_speed_vs_calm_pct",
                                              "peak_speed_over_celerity",
                                              "U0_over_c",
                                              "job_id",
                                              "grid_point"};

std::vector<std::string> cell_row(const Cell& c) {
  return {c.point.variant,
          exact_text(c.point.heading_deg),
          exact_text(c.point.Fr),
          exact_text(c.point.H_over_lambda),
          exact_text(c.point.lambda_over_L),
          sweep::status_text(c.status),
          c.surf,
          c.broach,
          c.broach_side,
          regime(c, LabelKind::surf),
          regime(c, LabelKind::broach),
          field(c.max_heading_dev_deg),
          field(c.broach_time_s),
          field(c.mean_speed_vs_celerity_pct),
          field(c.mean_speed_vs_calm_pct),
          field(c.peak_speed_over_celerity),
          field(c.calm_speed_mps / c.celerity_mps),
          c.job_id,
          c.on_grid ? "1" : "0"};
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

}  // namespace

std::string Plane::tag() const {
  const std::string h = "heading" + exact_text(heading_deg);
  return safe(variant) + "_" + safe(h) + "_" +
         (axis == PlaneAxis::lambda_over_L ? "lambda_at_H" + safe(exact_text(fixed))
                                           : "H_at_lambda" + safe(exact_text(fixed)));
}

std::string Plane::fixed_text() const {
  return (axis == PlaneAxis::lambda_over_L ? "H/λ = " : "λ/L = ") + exact_text(fixed);
}

std::string regime(const Cell& c, LabelKind kind) {
  if (!c.labelled) return c.status ? "unlabelled" : "pending";
  return kind == LabelKind::surf ? c.surf : c.broach;
}

std::vector<LabelKind> map_kinds(const Plane& plane) {
  if (plane.heading_deg == 0) return {LabelKind::surf};
  return {LabelKind::broach, LabelKind::surf};
}

std::vector<Plane> map_planes(const std::vector<Cell>& cells) {
  std::set<double> lambdas, Hs;
  for (const Cell& c : cells) {
    lambdas.insert(c.point.lambda_over_L);
    Hs.insert(c.point.H_over_lambda);
  }
  std::vector<PlaneAxis> axes;
  if (lambdas.size() >= 2 || Hs.size() < 2) axes.push_back(PlaneAxis::lambda_over_L);
  if (Hs.size() >= 2) axes.push_back(PlaneAxis::H_over_lambda);
  std::vector<Plane> out;
  for (PlaneAxis a : axes) {
    std::map<std::tuple<std::string, double, double>, Plane> planes;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell& c = cells[i];
      if (!c.on_grid) continue;  // a refinement run: on its line's boundaries, not a cell of the map
      auto& p = planes[{c.point.variant, c.point.heading_deg, fixed_value(c, a)}];
      p.variant = c.point.variant;
      p.heading_deg = c.point.heading_deg;
      p.axis = a;
      p.fixed = fixed_value(c, a);
      p.cells.push_back(i);
      p.x_values.push_back(axis_value(c, a));
      p.Fr_values.push_back(c.point.Fr);
    }
    for (auto& [k, p] : planes) {
      for (auto* v : {&p.x_values, &p.Fr_values}) {
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

std::pair<std::vector<double>, std::vector<double>> celerity_line(const Plane& p, int samples) {
  std::vector<double> x, Fr;
  if (p.x_values.empty()) return {x, Fr};
  const double lo = p.x_values.front(), hi = p.x_values.back();
  if (p.axis == PlaneAxis::H_over_lambda) {
    x = {lo, hi};
    Fr = {celerity_froude(p.fixed), celerity_froude(p.fixed)};
    return {x, Fr};
  }
  const int n = hi > lo ? std::max(samples, 2) : 1;
  for (int i = 0; i < n; ++i) {
    const double v = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    x.push_back(v);
    Fr.push_back(celerity_froude(v));
  }
  return {x, Fr};
}

std::vector<Polyline> plane_boundaries(const Plane& p, LabelKind kind,
                                       const std::vector<GridLine>& lines) {
  // Points of each transition, by x.
  std::map<std::string, std::map<double, std::vector<double>>> points;
  std::vector<std::string> order;
  for (const GridLine& g : lines) {
    if (g.fixed.variant != p.variant || !same(g.fixed.heading_deg, p.heading_deg)) continue;
    const double fixed = p.axis == PlaneAxis::lambda_over_L ? g.fixed.H_over_lambda : g.fixed.lambda_over_L;
    const double x = p.axis == PlaneAxis::lambda_over_L ? g.fixed.lambda_over_L : g.fixed.H_over_lambda;
    if (!same(fixed, p.fixed)) continue;
    for (const Boundary& b : g.boundaries) {
      if (b.kind != kind || b.rule == "U0 = c") continue;  // that one is the U0 = c line itself
      const std::string name = b.from + " → " + b.to;
      if (!points.count(name)) order.push_back(name);
      points[name][x].push_back(b.at);
    }
  }
  // Chains: a point continues the chain ending at the previous x nearest to it in Fr, if
  // within three Fr steps of the grid; else it starts a new chain.
  double step = 0;
  for (std::size_t i = 1; i < p.Fr_values.size(); ++i) {
    const double d = p.Fr_values[i] - p.Fr_values[i - 1];
    step = step == 0 ? d : std::min(step, d);
  }
  const double reach = step > 0 ? 3 * step : std::numeric_limits<double>::infinity();
  std::vector<Polyline> out;
  for (const auto& name : order) {
    std::vector<Polyline> chains;
    std::vector<std::size_t> open;  // chains ending at the previous x
    for (std::size_t xi = 0; xi < p.x_values.size(); ++xi) {
      const double x = p.x_values[xi];
      std::vector<std::size_t> next;
      const auto it = points[name].find(x);
      if (it != points[name].end()) {
        std::vector<bool> used(open.size(), false);
        for (double Fr : it->second) {
          std::size_t best = open.size();
          double best_d = reach;
          for (std::size_t k = 0; k < open.size(); ++k) {
            const double d = std::abs(chains[open[k]].Fr.back() - Fr);
            if (!used[k] && d <= best_d) {
              best = k;
              best_d = d;
            }
          }
          if (best < open.size()) {
            used[best] = true;
            chains[open[best]].x.push_back(x);
            chains[open[best]].Fr.push_back(Fr);
            next.push_back(open[best]);
          } else {
            chains.push_back({name, {x}, {Fr}});
            next.push_back(chains.size() - 1);
          }
        }
      }
      open = next;
    }
    for (std::size_t k = 0; k < chains.size(); ++k) {
      if (k) chains[k].name += " (" + std::to_string(k + 1) + ")";
      out.push_back(std::move(chains[k]));
    }
  }
  return out;
}

std::vector<std::pair<double, double>> refined_points_across(const Plane& p, LabelKind kind,
                                                            const std::vector<GridLine>& across) {
  double step = 0;
  for (std::size_t i = 1; i < p.x_values.size(); ++i)
    step = i == 1 ? p.x_values[1] - p.x_values[0] : std::min(step, p.x_values[i] - p.x_values[i - 1]);
  std::vector<std::pair<double, double>> out;
  const LineAxis along = p.axis == PlaneAxis::lambda_over_L ? LineAxis::lambda_over_L : LineAxis::H_over_lambda;
  for (const GridLine& g : across) {
    if (g.along != along || g.fixed.variant != p.variant || !same(g.fixed.heading_deg, p.heading_deg)) continue;
    if (!same(p.axis == PlaneAxis::lambda_over_L ? g.fixed.H_over_lambda : g.fixed.lambda_over_L, p.fixed)) continue;
    for (const Boundary& b : g.boundaries)
      if (b.kind == kind && b.rule != "U0 = c" && b.above - b.below < step * (1 - 1e-9)) out.emplace_back(b.at, g.fixed.Fr);
  }
  return out;
}

std::vector<ReferenceCurve> read_reference_curves(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the reference boundaries file");
  classify::skip_utf8_bom(in);
  InputIssues issues;
  std::map<std::string, int> col;
  std::vector<ReferenceCurve> curves;
  std::map<std::string, std::size_t> by_key;
  std::string line;
  int n = 0;
  bool header = false;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = file.string() + " line " + std::to_string(n);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto f = split_csv_line(line);
    if (!header) {
      header = true;
      width = f.size();
      for (std::size_t i = 0; i < f.size(); ++i) col[f[i]] = static_cast<int>(i);
      for (const char* req : {"curve", "axis", "x", "Fr"})
        if (!col.count(req))
          issues.add(where, std::string("missing column ") + req +
                                " (expected curve,axis,fixed,x,Fr[,map])");
      if (!issues.empty()) issues.throw_if_any();
      continue;
    }
    if (f.size() != width) {
      issues.add(where,
                 std::to_string(f.size()) + " fields, the header has " + std::to_string(width));
      continue;
    }
    const auto get = [&](const char* k) -> std::string { return col.count(k) ? f[col[k]] : ""; };
    ReferenceCurve key;
    key.name = get("curve");
    if (key.name.empty()) issues.add(where, "curve: empty name");
    const std::string axis = get("axis");
    if (axis == "lambda_over_L")
      key.axis = PlaneAxis::lambda_over_L;
    else if (axis == "H_over_lambda")
      key.axis = PlaneAxis::H_over_lambda;
    else
      issues.add(where, "axis: expected lambda_over_L or H_over_lambda, got '" + axis + "'");
    const std::string fixed = get("fixed");
    if (!fixed.empty()) {
      key.fixed = parse_finite(fixed);
      if (!key.fixed) issues.add(where, "fixed: not a number: '" + fixed + "'");
    }
    const std::string map = get("map");
    key.map = map.empty() ? "any" : map;
    if (key.map != "any" && key.map != "surf" && key.map != "broach")
      issues.add(where, "map: expected surf, broach or any, got '" + map + "'");
    const auto x = parse_finite(get("x"));
    const auto Fr = parse_finite(get("Fr"));
    if (!x) issues.add(where, "x: not a number: '" + get("x") + "'");
    if (!Fr) issues.add(where, "Fr: not a number: '" + get("Fr") + "'");
    if (!x || !Fr) continue;
    const std::string k = key.name + "|" + name(key.axis) + "|" + fixed + "|" + key.map;
    auto [it, fresh] = by_key.try_emplace(k, curves.size());
    if (fresh) curves.push_back(key);
    curves[it->second].x.push_back(*x);
    curves[it->second].Fr.push_back(*Fr);
  }
  if (!header)
    issues.add(file.string() + " line " + std::to_string(std::max(n, 1)), "no header row");
  issues.throw_if_any();
  return curves;
}

bool curve_on_plane(const ReferenceCurve& c, const Plane& p) {
  if (c.axis != p.axis || (c.fixed && !same(*c.fixed, p.fixed))) return false;
  if (c.variant && *c.variant != p.variant) return false;
  return !c.heading_deg || same(*c.heading_deg, p.heading_deg);
}

namespace {
/// The curve at x by linear interpolation in its points sorted by x; NaN outside them.
double curve_at(const ReferenceCurve& c, double x) {
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (std::isfinite(c.x[i]) && std::isfinite(c.Fr[i])) pts.emplace_back(c.x[i], c.Fr[i]);
  std::sort(pts.begin(), pts.end());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (same(pts[i].first, x)) return pts[i].second;
    if (i + 1 < pts.size() && pts[i].first < x && x < pts[i + 1].first) {
      const double w = (x - pts[i].first) / (pts[i + 1].first - pts[i].first);
      return pts[i].second + w * (pts[i + 1].second - pts[i].second);
    }
  }
  return kNaN;
}
}  // namespace

std::vector<ThresholdDistance> threshold_distances(const std::vector<GridLine>& lines,
                                                   const std::vector<ReferenceCurve>& curves) {
  std::vector<ThresholdDistance> out;
  for (const GridLine& g : lines) {
    // The lowest boundary into surf-riding from a free-running label below it (none,
    // marginal, or overtaking: a craft still settling after a surge past the crest).
    const Boundary* capture = nullptr;
    for (const Boundary& b : g.boundaries)
      if (b.kind == LabelKind::surf && b.to == "surf-riding" && b.from != "wave-blocking") {
        capture = &b;
        break;
      }
    if (!capture) continue;
    for (const ReferenceCurve& c : curves) {
      if (c.line_kind != "threshold") continue;
      if ((c.variant && *c.variant != g.fixed.variant) ||
          (c.heading_deg && !same(*c.heading_deg, g.fixed.heading_deg)))
        continue;
      const bool along_lambda = c.axis == PlaneAxis::lambda_over_L;
      const double fixed = along_lambda ? g.fixed.H_over_lambda : g.fixed.lambda_over_L;
      if (c.fixed && !same(*c.fixed, fixed)) continue;
      const double Fr = curve_at(c, along_lambda ? g.fixed.lambda_over_L : g.fixed.H_over_lambda);
      if (!std::isfinite(Fr)) continue;
      const bool seen = std::any_of(out.begin(), out.end(), [&](const ThresholdDistance& d) {
        return d.curve == c.name && d.line.variant == g.fixed.variant && same(d.line.heading_deg, g.fixed.heading_deg) &&
               same(d.line.H_over_lambda, g.fixed.H_over_lambda) && same(d.line.lambda_over_L, g.fixed.lambda_over_L);
      });
      if (seen) continue;  // the same line on the other plane through it
      ThresholdDistance d;
      d.line = g.fixed;
      d.curve = c.name;
      d.Fr_simulated = capture->at;
      d.Fr_threshold = Fr;
      d.grid_step_Fr = capture->above - capture->below;
      out.push_back(d);
    }
  }
  return out;
}

void print_threshold_distances(std::ostream& os, const std::vector<ThresholdDistance>& d) {
  std::vector<std::pair<std::string, std::string>> names;  // (variant, curve), first-seen order
  for (const auto& x : d)
    if (std::find(names.begin(), names.end(), std::pair{x.line.variant, x.curve}) == names.end())
      names.emplace_back(x.line.variant, x.curve);
  if (names.empty()) return;
  os << "Analytical surf-riding threshold vs the simulated capture boundary (Fr_threshold - "
        "Fr_simulated; > 0: the line lies above; threshold_distances.csv):\n";
  for (const auto& [variant, curve] : names) {
    double sum = 0, lo = 1e300, hi = -1e300, step = 0;
    int n = 0;
    for (const auto& x : d) {
      if (x.line.variant != variant || x.curve != curve) continue;
      const double v = x.distance();
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      step = std::max(step, x.grid_step_Fr);
      ++n;
    }
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "  " << variant << ", " << curve << ": " << n
         << (n == 1 ? " line" : " lines") << ", mean " << std::showpos << sum / n << ", range "
         << lo << " to " << hi << std::noshowpos << " (grid step in Fr " << step << ")\n";
    os << line.str();
  }
}


void write_boundaries(const fs::path& file, const std::vector<GridLine>& lines, LineAxis along) {
  std::vector<std::string> header = {"variant", "heading_deg"};
  for (LineAxis a : {LineAxis::Fr, LineAxis::H_over_lambda, LineAxis::lambda_over_L})
    if (a != along) header.push_back(name(a));
  const std::string x = name(along);
  for (const std::string& h : {std::string("kind"), std::string("from"), std::string("to"), x, x + "_below", x + "_above",
                               std::string("rule")})
    header.push_back(h);
  std::vector<std::vector<std::string>> rows;
  for (const GridLine& g : lines) {
    std::vector<std::string> key = {g.fixed.variant, exact_text(g.fixed.heading_deg)};
    for (double v : {g.fixed.Fr, g.fixed.H_over_lambda, g.fixed.lambda_over_L})
      if (!std::isnan(v)) key.push_back(exact_text(v));
    const auto add = [&](std::vector<std::string> tail) {
      std::vector<std::string> r = key;
      r.insert(r.end(), tail.begin(), tail.end());
      rows.push_back(std::move(r));
    };
    if (g.points.empty()) continue;
    const std::string lo = exact_text(g.points.front().x);
    add({"surf", "", g.first_surf, lo, "", lo, "lowest labelled grid point (begins at or below)"});
    add({"broach", "", g.first_broach, lo, "", lo, "lowest labelled grid point (begins at or below)"});
    for (const Boundary& b : g.boundaries)
      add({name(b.kind), b.from, b.to, exact_text(b.at), exact_text(b.below), exact_text(b.above), b.rule});
  }
  write_csv(file, header, rows);
}

MapsResult write_maps(const SweepOutcomes& sweep, const fs::path& dir,
                      const std::vector<ReferenceCurve>& reference, const BoundaryThresholds& t) {
  MapsResult res;
  fs::create_directories(dir);
  res.lines = grid_lines(sweep.cells, t);

  // Every cell, and every boundary.
  {
    std::vector<std::vector<std::string>> rows;
    for (const Cell& c : sweep.cells) rows.push_back(cell_row(c));
    write_csv(dir / "cells.csv", kCellHeader, rows);
    res.files.push_back(dir / "cells.csv");
  }
  write_boundaries(dir / "boundaries.csv", res.lines, LineAxis::Fr);
  res.files.push_back(dir / "boundaries.csv");
  nlohmann::json boundary_files = {{"Fr", "boundaries.csv"}};
  for (LineAxis axis : {LineAxis::lambda_over_L, LineAxis::H_over_lambda}) {
    std::vector<GridLine> across;
    for (GridLine& g : grid_lines(sweep.cells, t, axis))
      if (g.points.size() >= 2) across.push_back(std::move(g));
    if (across.empty()) continue;
    const std::string file = std::string("boundaries_along_") + name(axis) + ".csv";
    write_boundaries(dir / file, across, axis);
    res.files.push_back(dir / file);
    boundary_files[name(axis)] = file;
    res.lines_across.insert(res.lines_across.end(), across.begin(), across.end());
  }

  res.threshold_distances = threshold_distances(res.lines, reference);
  if (std::any_of(reference.begin(), reference.end(),
                  [](const ReferenceCurve& c) { return c.line_kind == "threshold"; })) {
    std::vector<std::vector<std::string>> rows;
    for (const ThresholdDistance& d : res.threshold_distances)
      rows.push_back({d.line.variant, exact_text(d.line.heading_deg), exact_text(d.line.H_over_lambda), exact_text(d.line.lambda_over_L),
                      d.curve, exact_text(d.Fr_simulated), exact_text(d.Fr_threshold), exact_text(d.distance()),
                      exact_text(d.grid_step_Fr)});
    write_csv(dir / "threshold_distances.csv",
              {"variant", "heading_deg", "H_over_lambda", "lambda_over_L", "curve",
               "Fr_simulated", "Fr_threshold", "distance_Fr", "grid_step_Fr"},
              rows);
    res.files.push_back(dir / "threshold_distances.csv");
  }

  nlohmann::json figures = nlohmann::json::array();
  for (const Plane& p : map_planes(sweep.cells)) {
    const std::string tag = p.tag();
    const std::string plane_csv = "plane_" + tag + ".csv";
    {
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i : p.cells) {
        auto r = cell_row(sweep.cells[i]);
        r.insert(r.begin() + 5, exact_text(axis_value(sweep.cells[i], p.axis)));
        rows.push_back(std::move(r));
      }
      auto header = kCellHeader;
      header.insert(header.begin() + 5, "x");
      write_csv(dir / plane_csv, header, rows);
      res.files.push_back(dir / plane_csv);
    }
    const auto [cx, cFr] = celerity_line(p);
    const auto lines_rows = [&, cx = cx, cFr = cFr](std::optional<LabelKind> kind) {
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i = 0; i < cx.size(); ++i)
        rows.push_back({"U0 = c", "celerity", exact_text(cx[i]), exact_text(cFr[i])});
      if (!kind) return rows;
      for (const Polyline& l : plane_boundaries(p, *kind, res.lines))
        for (std::size_t i = 0; i < l.x.size(); ++i)
          rows.push_back({l.name, "boundary", exact_text(l.x[i]), exact_text(l.Fr[i])});
      for (const auto& [x, Fr] : refined_points_across(p, *kind, res.lines_across))
        rows.push_back({"found along " + std::string(p.axis == PlaneAxis::lambda_over_L ? "λ/L" : "H/λ"),
                        "boundary_point", exact_text(x), exact_text(Fr)});
      for (const ReferenceCurve& r : reference) {
        if (!curve_on_plane(r, p)) continue;
        if (r.map != "any" && r.map != name(*kind)) continue;
        for (std::size_t i = 0; i < r.x.size(); ++i)
          rows.push_back({r.name, r.line_kind, exact_text(r.x[i]), exact_text(r.Fr[i])});
      }
      return rows;
    };
    const std::vector<std::string> lines_header = {"line", "kind", "x", "Fr"};
    const std::string where =
        p.variant + ", heading " + deg_text(p.heading_deg) + ", " + p.fixed_text();
    const auto figure = [&](const std::string& fname, const std::string& kind,
                            const std::string& title) {
      nlohmann::json f = plane_figure(p, fname, kind, title, plane_csv);
      f["variant"] = p.variant;
      f["fixed"] = {
          {"axis", p.axis == PlaneAxis::lambda_over_L ? "H_over_lambda" : "lambda_over_L"},
          {"value", p.fixed}};
      return f;
    };
    for (LabelKind k : map_kinds(p)) {
      const std::string fname = std::string(name(k)) + "_map_" + tag;
      nlohmann::json f = figure(fname, std::string(name(k)) + "_map", kind_title(k) + ": " + where);
      f["regime_column"] = std::string(name(k)) + "_regime";
      if (k == LabelKind::broach) f["contour_column"] = "max_heading_dev_deg";
      write_csv(dir / (fname + "_lines.csv"), lines_header, lines_rows(k));
      res.files.push_back(dir / (fname + "_lines.csv"));
      figures.push_back(f);
    }
    if (p.x_values.size() >= 2 && p.Fr_values.size() >= 2) {
      const std::pair<const char*, const char*> metrics[] = {
          {"mean_speed_vs_celerity_pct", "Mean speed vs wave celerity, 100 (ū − c) / c (%)"},
          {"mean_speed_vs_calm_pct", "Mean speed vs calm-water speed, 100 (ū − U0) / U0 (%)"}};
      for (const auto& [metric, label] : metrics) {
        const std::string short_name = std::string(metric) == "mean_speed_vs_celerity_pct"
                                           ? "speed_vs_celerity_"
                                           : "speed_vs_calm_";
        const std::string fname = short_name + tag;
        nlohmann::json f = figure(fname, "speed_surface", std::string(label) + ": " + where);
        f["metric_column"] = metric;
        f["metric_label"] = label;
        write_csv(dir / (fname + "_lines.csv"), lines_header, lines_rows(std::nullopt));
        res.files.push_back(dir / (fname + "_lines.csv"));
        figures.push_back(f);
      }
    }
  }

  nlohmann::json idx;
  idx["format"] = "broach-maps";
  idx["format_version"] = 1;
  idx["source"] = fs::absolute(sweep.file).string();
  idx["spec_key"] = sweep.header.spec_key;
  idx["solver_version"] = sweep.header.solver_version;
  idx["git_commit"] = sweep.header.git_commit;
  idx["labels_from"] =
      sweep.from_store ? "store summary (broach classify)" : "classified in memory";
  idx["cells_csv"] = "cells.csv";
  idx["boundaries_csv"] = "boundaries.csv";
  idx["boundaries_along"] = boundary_files;
  idx["categories"] = {{"surf", {"none", "marginal", "surf-riding", "wave-blocking", "overtaking"}},
                       {"broach", {"none", "marginal", "broach"}}};
  idx["figures"] = figures;
  {
    std::ofstream out(dir / "figures.json");
    out << idx.dump(1) << "\n";
    if (!out) throw std::runtime_error("writing " + (dir / "figures.json").string() + " failed");
  }
  res.files.push_back(dir / "figures.json");
  res.index = std::move(idx);
  return res;
}

nlohmann::json plane_figure(const Plane& p, const std::string& fname, const std::string& kind,
                            const std::string& title, const std::string& cells_csv) {
  nlohmann::json f;
  f["name"] = fname;
  f["kind"] = kind;
  f["title"] = title;
  f["cells_csv"] = cells_csv;
  f["lines_csv"] = fname + "_lines.csv";
  f["x_column"] = "x";
  f["x_label"] = p.axis == PlaneAxis::lambda_over_L ? "λ/L (–)" : "H/λ (–)";
  f["y_column"] = "Fr";
  f["y_label"] = "Fr = U0 / √(g Lpp) (–)";
  f["heading_deg"] = p.heading_deg;
  f["outputs"] = {fname + ".png", fname + ".svg"};
  return f;
}

void print_boundaries(std::ostream& os, const std::vector<GridLine>& lines) {
  os << "Boundaries (Fr at which each regime begins; rule in brackets, docs/maps.md):\n";
  std::ostringstream tmp;
  for (const GridLine& g : lines) {
    if (g.points.empty()) continue;
    for (LabelKind k : {LabelKind::surf, LabelKind::broach}) {
      if (k == LabelKind::broach && g.fixed.heading_deg == 0) {
        bool any = false;
        for (const auto& b : g.boundaries) any |= b.kind == LabelKind::broach;
        if (!any && g.first_broach == "none") continue;
      }
      os << "  " << g.fixed.variant << "  heading " << exact_text(g.fixed.heading_deg) << "  H/λ "
         << exact_text(g.fixed.H_over_lambda) << "  λ/L " << exact_text(g.fixed.lambda_over_L) << "  " << name(k) << ": "
         << (k == LabelKind::surf ? g.first_surf : g.first_broach) << " from Fr "
         << exact_text(g.points.front().x);
      for (const auto& b : g.boundaries) {
        if (b.kind != k) continue;
        os << " | " << b.to << " from Fr " << std::fixed << std::setprecision(4) << b.at
           << std::defaultfloat << " [" << b.rule << "]";
      }
      os << "\n";
    }
  }
}

}  // namespace broach::postproc

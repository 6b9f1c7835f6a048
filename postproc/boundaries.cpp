#include "postproc/boundaries.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "solver/core/text.hpp"

namespace broach::postproc {

const char* name(LabelKind kind) { return kind == LabelKind::surf ? "surf" : "broach"; }

const char* name(LineAxis axis) {
  static constexpr const char* names[] = {"Fr", "H_over_lambda", "lambda_over_L"};  // in enum order
  return names[static_cast<int>(axis)];
}

double coordinate(const Cell& c, LineAxis axis) {
  switch (axis) {
    case LineAxis::Fr:
      return c.point.Fr;
    case LineAxis::H_over_lambda:
      return c.point.H_over_lambda;
    case LineAxis::lambda_over_L:
      return c.point.lambda_over_L;
  }
  return kNaN;
}

BoundaryThresholds boundary_thresholds(const classify::ClassifyParams& p) {
  BoundaryThresholds t;
  t.marginal_surf_fraction = p.marginal_surf_fraction;
  t.capture_mean_tol = p.capture_mean_tol;
  t.broach_heading_dev_deg = classify::rad_to_deg(p.broach_heading_dev_rad);
  return t;
}

namespace {

bool captured(const std::string& s) { return s == "surf-riding" || s == "wave-blocking"; }
bool uncaptured_slow(const std::string& s) { return s == "none" || s == "marginal"; }


/// Linear interpolation along the line of metric m (m_lo at x_lo, m_hi at x_hi) to
/// `threshold`, if the two values bracket it; else nullopt.
std::optional<double> crossing(double x_lo, double m_lo, double x_hi, double m_hi, double threshold) {
  if (!std::isfinite(m_lo) || !std::isfinite(m_hi) || m_lo == m_hi) return std::nullopt;
  if (threshold < std::min(m_lo, m_hi) || threshold > std::max(m_lo, m_hi)) return std::nullopt;
  return x_lo + (threshold - m_lo) / (m_hi - m_lo) * (x_hi - x_lo);
}

Boundary between(LabelKind kind, const LinePoint& a, const LinePoint& b, double celerity_x,
                 const BoundaryThresholds& t) {
  Boundary out;
  out.kind = kind;
  out.from = kind == LabelKind::surf ? a.surf : a.broach;
  out.to = kind == LabelKind::surf ? b.surf : b.broach;
  out.below = a.x;
  out.above = b.x;
  std::optional<double> at;
  std::string rule;
  const auto speed_ratio = [](const LinePoint& p) {
    return 1.0 + p.mean_speed_vs_celerity_pct / 100.0;
  };
  if (kind == LabelKind::surf) {
    const std::string &x = out.from, &y = out.to;
    if (captured(x) && captured(y)) {
      if (celerity_x >= a.x && celerity_x <= b.x) at = celerity_x;
      rule = "U0 = c";
    } else if ((x == "none" && y == "marginal") || (x == "marginal" && y == "none")) {
      at = crossing(a.x, a.peak_speed_over_celerity, b.x, b.peak_speed_over_celerity, t.marginal_surf_fraction);
      rule = "peak_speed_over_celerity = " + short_text(t.marginal_surf_fraction);
    } else if (x == "overtaking" || y == "overtaking") {
      const double thr = 1.0 + t.capture_mean_tol;
      at = crossing(a.x, speed_ratio(a), b.x, speed_ratio(b), thr);
      rule = "mean_speed_over_celerity = " + short_text(thr);
    } else if ((uncaptured_slow(x) && captured(y)) || (captured(x) && uncaptured_slow(y))) {
      const double thr = 1.0 - t.capture_mean_tol;
      at = crossing(a.x, speed_ratio(a), b.x, speed_ratio(b), thr);
      rule = "mean_speed_over_celerity = " + short_text(thr);
    }
  } else {
    if (out.from == "none" || out.to == "none") {
      at = crossing(a.x, a.max_heading_dev_deg, b.x, b.max_heading_dev_deg, t.broach_heading_dev_deg);
      rule = "max_heading_dev_deg = " + short_text(t.broach_heading_dev_deg);
    }
  }
  if (at) {
    out.at = *at;
    out.rule = rule;
  } else {
    out.at = 0.5 * (a.x + b.x);
    out.rule = "midpoint";
  }
  return out;
}

// Where U0 = c on a line: the Froude number of the wave's celerity along Fr, the wave
// length whose celerity is U0 along λ/L; along H/λ neither changes.
double celerity_on(const GridLine& g) {
  switch (g.along) {
    case LineAxis::Fr:
      return celerity_froude(g.fixed.lambda_over_L);
    case LineAxis::lambda_over_L:
      return celerity_lambda_over_L(g.fixed.Fr);
    case LineAxis::H_over_lambda:
      return kNaN;
  }
  return kNaN;
}

}  // namespace

std::vector<Boundary> line_boundaries(LabelKind kind, std::vector<LinePoint> points,
                                      double celerity_x, const BoundaryThresholds& t) {
  std::sort(points.begin(), points.end(), [](const LinePoint& a, const LinePoint& b) { return a.x < b.x; });
  std::vector<Boundary> out;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const std::string& x = kind == LabelKind::surf ? points[i - 1].surf : points[i - 1].broach;
    const std::string& y = kind == LabelKind::surf ? points[i].surf : points[i].broach;
    if (x != y) out.push_back(between(kind, points[i - 1], points[i], celerity_x, t));
  }
  return out;
}

std::vector<GridLine> grid_lines(const std::vector<Cell>& cells, const BoundaryThresholds& t,
                                 LineAxis along) {
  using Key = std::tuple<std::string, double, double, double, double>;  // NaN for `along`
  const auto fixed = [along](LineAxis a, double v) { return a == along ? 0.0 : v; };
  std::map<Key, GridLine> lines;
  for (const Cell& c : cells) {
    const sweep::RunPoint& p = c.point;
    const Key k{p.variant, p.heading_deg, fixed(LineAxis::Fr, p.Fr), fixed(LineAxis::H_over_lambda, p.H_over_lambda),
                fixed(LineAxis::lambda_over_L, p.lambda_over_L)};
    auto [it, fresh] = lines.try_emplace(k);
    if (fresh) {
      GridLine& g = it->second;
      g.along = along;
      g.fixed = c.point;
      (along == LineAxis::Fr              ? g.fixed.Fr
       : along == LineAxis::H_over_lambda ? g.fixed.H_over_lambda
                                          : g.fixed.lambda_over_L) = kNaN;
    }
    if (!c.labelled) continue;
    it->second.points.push_back({coordinate(c, along), c.surf, c.broach, c.mean_speed_vs_celerity_pct,
                                 c.peak_speed_over_celerity, c.max_heading_dev_deg});
  }
  std::vector<GridLine> out;
  for (auto& [k, line] : lines) {
    std::sort(line.points.begin(), line.points.end(), [](const LinePoint& a, const LinePoint& b) { return a.x < b.x; });
    if (!line.points.empty()) {
      line.first_surf = line.points.front().surf;
      line.first_broach = line.points.front().broach;
    }
    const double cx = celerity_on(line);
    line.boundaries = line_boundaries(LabelKind::surf, line.points, cx, t);
    for (auto& b : line_boundaries(LabelKind::broach, line.points, cx, t)) line.boundaries.push_back(std::move(b));
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace broach::postproc

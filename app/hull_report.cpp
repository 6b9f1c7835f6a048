#include "app/hull_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace broach::app {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

ojson column_json(const Report& rep, std::size_t k) {
  ojson j = rep.meta[k];
  for (const auto& s : rep.sections)
    for (const auto& r : s.rows)
      if (!j.contains(r.key)) j[r.key] = r.values[k];
  if (!rep.gz.empty()) {
    ojson gz = ojson::array();
    for (const auto& g : rep.gz[k])
      gz.push_back({{"heel_deg", std::round(g.heel_rad / kDeg * 1e9) / 1e9},
                    {"GZ_m", g.GZ_m},
                    {"trim_deg", g.trim_rad / kDeg}});
    j["GZ"] = gz;
  }
  if (k < rep.exported.size() && !rep.exported[k].empty()) j["exported_file"] = rep.exported[k];
  return j;
}

}  // namespace

void print_json(const Report& rep, bool keyed_by_column, std::ostream& out) {
  ojson j;
  if (keyed_by_column)
    for (std::size_t k = 0; k < rep.columns.size(); ++k) j[rep.columns[k]] = column_json(rep, k);
  else
    j = column_json(rep, 0);
  out << j.dump(2) << "\n";
}

void print_text(const Report& rep, std::ostream& out) {
  std::size_t wl = 8, wu = 4;
  for (const auto& s : rep.sections)
    for (const auto& r : s.rows)
      wl = std::max(wl, r.label.size()), wu = std::max(wu, r.unit.size());
  std::vector<std::size_t> wc;
  for (const auto& c : rep.columns) wc.push_back(std::max<std::size_t>(10, c.size()));
  auto cell = [](double v, int p) {
    std::ostringstream s;
    // Values that round to zero print as 0, not -0.
    if (std::isfinite(v))
      s << std::fixed << std::setprecision(p) << (std::abs(v) < 0.5 * std::pow(10.0, -p) ? 0.0 : v);
    else
      s << "-";
    return s.str();
  };
  for (const auto& h : rep.header) out << h << "\n";
  auto column_header = [&](const std::string& first, const std::string& unit) {
    out << "  " << std::left << std::setw(static_cast<int>(wl)) << first << "  "
        << std::setw(static_cast<int>(wu)) << unit;
    for (std::size_t k = 0; k < rep.columns.size(); ++k)
      out << "  " << std::right << std::setw(static_cast<int>(wc[k])) << rep.columns[k];
    out << "\n";
  };
  for (const auto& s : rep.sections) {
    out << "\n" << s.title << "\n";
    column_header("quantity", "unit");
    for (const auto& r : s.rows) {
      out << "  " << std::left << std::setw(static_cast<int>(wl)) << r.label << "  "
          << std::setw(static_cast<int>(wu)) << r.unit;
      for (std::size_t k = 0; k < r.values.size(); ++k)
        out << "  " << std::right << std::setw(static_cast<int>(wc[k]))
            << cell(r.values[k], r.precision);
      if (!r.note.empty()) out << "  " << r.note;
      out << "\n";
    }
  }
  if (!rep.gz.empty()) {
    out << "\nGZ curve (righting lever at constant displacement, free trim; heel positive "
           "starboard down)\n";
    out << "  " << std::right << std::setw(8) << "heel deg";
    for (std::size_t k = 0; k < rep.columns.size(); ++k)
      out << "  " << std::setw(static_cast<int>(std::max<std::size_t>(wc[k], 7)))
          << rep.columns[k] + " GZ m"
          << "  " << std::setw(9) << "trim deg";
    out << "\n";
    for (std::size_t i = 0; i < rep.gz.front().size(); ++i) {
      out << "  " << std::setw(8) << cell(rep.gz.front()[i].heel_rad / kDeg, 0);
      for (std::size_t k = 0; k < rep.columns.size(); ++k) {
        const std::string head = rep.columns[k] + " GZ m";
        out << "  " << std::setw(static_cast<int>(std::max<std::size_t>({wc[k], 7, head.size()})))
            << cell(rep.gz[k][i].GZ_m, 3) << "  " << std::setw(9)
            << cell(rep.gz[k][i].trim_rad / kDeg, 2);
      }
      out << "\n";
    }
  }
  bool any = false;
  for (const auto& e : rep.exported)
    if (!e.empty()) {
      if (!any) out << "\n";
      any = true;
      out << "mesh written to " << e << "\n";
    }
}

}  // namespace broach::app

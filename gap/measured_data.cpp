#include "gap/measured_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "classify/csv_trace.hpp"
#include "solver/core/text.hpp"
#include "solver/output_file.hpp"

namespace broach::gap {
namespace fs = std::filesystem;
namespace {

std::string at_line(const fs::path& f, int line) { return f.string() + " line " + std::to_string(line); }

// The range a prescribed condition must lie in (the model's captive tests can reproduce it).
struct Range {
  double lo, hi;
  bool lo_open;
  const char* text;
};
Range input_range(const std::string& c) {
  if (c == "Fr") return {0, 3, true, "in (0, 3]"};
  if (c == "beta_deg") return {-45, 45, false, "in [-45, 45]"};
  if (c == "phi_deg") return {-45, 45, false, "in [-45, 45]"};
  if (c == "omega_rad_s") return {0, 10, true, "in (0, 10]"};
  if (c == "amplitude") return {0, 90, true, "> 0 (m for sway, deg for yaw, at most 90)"};
  return {-1e300, 1e300, false, ""};
}

}  // namespace

std::string_view test_name(TestType t) {
  switch (t) {
    case TestType::calm_water: return "calm-water";
    case TestType::steady_drift: return "steady-drift";
    case TestType::heel: return "heel";
    case TestType::sway_oscillation: return "sway-oscillation";
    case TestType::yaw_oscillation: return "yaw-oscillation";
  }
  return "?";
}

const std::vector<TestType>& all_test_types() {
  static const std::vector<TestType> t{TestType::calm_water, TestType::steady_drift, TestType::heel,
                                       TestType::sway_oscillation, TestType::yaw_oscillation};
  return t;
}

std::optional<TestType> parse_test_type(std::string_view name) {
  for (auto t : all_test_types())
    if (test_name(t) == name) return t;
  return std::nullopt;
}

std::string test_type_list() {
  std::string s;
  for (auto t : all_test_types()) s += (s.empty() ? "" : ", ") + std::string(test_name(t));
  return s;
}

bool is_oscillation(TestType t) {
  return t == TestType::sway_oscillation || t == TestType::yaw_oscillation;
}

const std::vector<std::string>& input_columns(TestType t) {
  static const std::vector<std::string> calm{"Fr"}, drift{"Fr", "beta_deg", "phi_deg"}, heel{"Fr", "phi_deg"},
      osc{"Fr", "omega_rad_s", "amplitude"};
  switch (t) {
    case TestType::calm_water: return calm;
    case TestType::steady_drift: return drift;
    case TestType::heel: return heel;
    default: return osc;
  }
}

std::string abscissa_column(TestType t) {
  switch (t) {
    case TestType::calm_water: return "Fr";
    case TestType::steady_drift: return "beta_deg";
    case TestType::heel: return "phi_deg";
    default: return "omega_rad_s";
  }
}

const std::vector<std::string>& value_columns(TestType t) {
  static const std::vector<std::string> calm{"resistance_N", "trim_deg", "sinkage_m"},
      drift{"Xp", "Yp", "Kp", "Np"}, heel{"Yp", "Kp", "Np"},
      osc{"Yp_amp", "Yp_phase_deg", "Np_amp", "Np_phase_deg"};
  switch (t) {
    case TestType::calm_water: return calm;
    case TestType::steady_drift: return drift;
    case TestType::heel: return heel;
    default: return osc;
  }
}

static std::size_t column_index(const std::vector<std::string>& cols, std::string_view c) {
  const auto it = std::find(cols.begin(), cols.end(), c);
  if (it == cols.end()) throw std::invalid_argument("no column " + std::string(c));
  return static_cast<std::size_t>(it - cols.begin());
}
double TestTable::input(std::size_t p, std::string_view c) const {
  return points.at(p).inputs.at(column_index(input_columns(type), c));
}
double TestTable::value(std::size_t p, std::string_view c) const {
  return points.at(p).values.at(column_index(value_columns(type), c));
}

TestTable read_test_table(const fs::path& file, TestType type, InputIssues& issues) {
  TestTable t;
  t.type = type;
  t.file = file;
  std::ifstream in(file);
  if (!in) {
    issues.add(file.string(), "cannot open the file");
    return t;
  }
  classify::skip_utf8_bom(in);
  const auto& ins = input_columns(type);
  const auto& vals = value_columns(type);
  // Header -> (kind, index): kind 0 input, 1 value, 2 uncertainty.
  std::vector<std::pair<int, std::size_t>> map;
  bool header_ok = false, have_header = false;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string s(trim(line));
    if (s.empty()) continue;
    if (s[0] == '#') {
      t.comments.emplace_back(trim(std::string_view(s).substr(1)));
      continue;
    }
    const auto cells = split_csv_line(s);
    if (!have_header) {
      have_header = true;
      header_ok = true;
      std::vector<bool> seen_in(ins.size()), seen_val(vals.size()), seen_unc(vals.size());
      for (const auto& c : cells) {
        auto ii = std::find(ins.begin(), ins.end(), c);
        auto vi = std::find(vals.begin(), vals.end(), c);
        const bool unc = c.size() > 4 && c.ends_with("_unc");
        auto ui = unc ? std::find(vals.begin(), vals.end(), c.substr(0, c.size() - 4)) : vals.end();
        std::vector<bool>* seen = nullptr;
        std::size_t k = 0;
        int kind = -1;
        if (ii != ins.end()) kind = 0, k = ii - ins.begin(), seen = &seen_in;
        else if (vi != vals.end()) kind = 1, k = vi - vals.begin(), seen = &seen_val;
        else if (ui != vals.end()) kind = 2, k = ui - vals.begin(), seen = &seen_unc;
        if (kind < 0) {
          std::string expected;
          for (const auto& x : ins) expected += x + ",";
          for (const auto& x : vals) expected += x + ",";
          expected += " and optional <quantity>_unc";
          issues.add(at_line(file, n), "unknown column \"" + c + "\" for a " + std::string(test_name(type)) +
                                           " test: expected " + expected);
          header_ok = false;
          continue;
        }
        if ((*seen)[k]) {
          issues.add(at_line(file, n), "column \"" + c + "\" appears twice");
          header_ok = false;
        }
        (*seen)[k] = true;
        map.emplace_back(kind, k);
      }
      for (std::size_t k = 0; k < ins.size(); ++k)
        if (!seen_in[k]) issues.add(at_line(file, n), "missing column \"" + ins[k] + "\""), header_ok = false;
      for (std::size_t k = 0; k < vals.size(); ++k)
        if (!seen_val[k]) issues.add(at_line(file, n), "missing column \"" + vals[k] + "\""), header_ok = false;
      if (!header_ok) return t;
      continue;
    }
    if (cells.size() != map.size()) {
      issues.add(at_line(file, n), "expected " + std::to_string(map.size()) + " values, got " +
                                       std::to_string(cells.size()));
      continue;
    }
    TestPoint p;
    p.line = n;
    p.inputs.assign(ins.size(), 0.0);
    p.values.assign(vals.size(), 0.0);
    p.unc.assign(vals.size(), std::nan(""));
    bool ok = true;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto [kind, k] = map[i];
      const std::string& name = kind == 0 ? ins[k] : kind == 1 ? vals[k] : vals[k] + "_unc";
      const auto v = parse_finite(cells[i]);
      if (!v) {
        issues.add(at_line(file, n), "column \"" + name + "\": \"" + cells[i] + "\" is not a finite number");
        ok = false;
        continue;
      }
      if (kind == 0) {
        const Range r = input_range(name);
        if (*v > r.hi || *v < r.lo || (r.lo_open && *v == r.lo)) {
          std::ostringstream m;
          m << "column \"" << name << "\": " << *v << " is out of range, expected " << r.text;
          issues.add(at_line(file, n), m.str());
          ok = false;
        }
        p.inputs[k] = *v;
      } else if (kind == 1) {
        p.values[k] = *v;
      } else {
        if (!(*v > 0)) {
          issues.add(at_line(file, n), "column \"" + name + "\": an uncertainty must be > 0, got " + cells[i]);
          ok = false;
        }
        p.unc[k] = *v;
      }
    }
    if (ok) t.points.push_back(std::move(p));
  }
  if (!have_header) {
    issues.add(file.string(), "no header line (expected the columns of a " + std::string(test_name(type)) + " test)");
    return t;
  }
  if (header_ok && static_cast<int>(t.points.size()) < kMinPoints)
    issues.add(at_line(file, n), "too few points to fit: " + std::to_string(t.points.size()) + " (at least " +
                                     std::to_string(kMinPoints) + " needed)");
  return t;
}

std::vector<TestTable> read_measured_dir(const fs::path& dir) {
  InputIssues issues;
  std::vector<TestTable> out;
  if (!fs::is_directory(dir)) throw InputError("--measured", "\"" + dir.string() + "\" is not a folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const auto type = parse_test_type(f.stem().string());
    if (!type) {
      issues.add(f.string(), "unknown test type \"" + f.stem().string() +
                                 "\": the model reproduces only " + test_type_list() +
                                 " (name the file <test type>.csv)");
      continue;
    }
    out.push_back(read_test_table(f, *type, issues));
  }
  if (files.empty())
    issues.add(dir.string(), "no measured data: expected one or more of " + test_type_list() + " as .csv files");
  issues.throw_if_any();
  // Keep the canonical order of the test types.
  std::sort(out.begin(), out.end(), [](const TestTable& a, const TestTable& b) { return a.type < b.type; });
  return out;
}

void write_test_table(const fs::path& file, const TestTable& t, bool with_unc) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  write_file_atomically(file, [&](std::ostream& o) {
    for (const auto& c : t.comments) o << "# " << c << "\n";
    const auto& ins = input_columns(t.type);
    const auto& vals = value_columns(t.type);
    std::string header;
    for (const auto& c : ins) header += (header.empty() ? "" : ",") + c;
    for (const auto& c : vals) header += "," + c;
    if (with_unc)
      for (const auto& c : vals) header += "," + c + "_unc";
    o << header << "\n" << std::setprecision(10);
    for (const auto& p : t.points) {
      for (std::size_t i = 0; i < p.inputs.size(); ++i) o << (i ? "," : "") << p.inputs[i];
      for (double v : p.values) o << "," << v;
      if (with_unc)
        for (double u : p.unc) o << "," << u;
      o << "\n";
    }
  });
}

}  // namespace broach::gap

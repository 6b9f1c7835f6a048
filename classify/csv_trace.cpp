#include "classify/csv_trace.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <string_view>
#include <vector>

#include "solver/core/text.hpp"

namespace broach::classify {
namespace {

enum Col { kT, kU, kHeading, kYawRate, kNozzle, kXi, kNumCols };
constexpr std::array<std::string_view, kNumCols> kColNames = {
    "t_s", "u_wave_mps", "heading_deg", "yaw_rate_deg_s", "nozzle_deg", "xi_over_lambda"};
constexpr int kNumRequired = kXi;  // every column before xi_over_lambda is required

class Issues {
 public:
  explicit Issues(const std::string& source) : source_(source) {}
  void add(std::size_t line, std::string message) {
    if (issues_.size() < kMaxCsvIssues) {
      issues_.push_back({source_ + " line " + std::to_string(line), std::move(message)});
    } else {
      ++dropped_;
    }
  }
  void throw_if_any() {
    if (issues_.empty()) return;
    if (dropped_ > 0) {
      issues_.push_back({source_, "and " + std::to_string(dropped_) + " more problems"});
    }
    throw InputError(std::move(issues_));
  }

 private:
  const std::string& source_;
  std::vector<InputIssue> issues_;
  std::size_t dropped_ = 0;
};

std::string required_list() {
  std::string s;
  for (int c = 0; c < kNumRequired; ++c) {
    if (c > 0) s += ',';
    s += kColNames[c];
  }
  return s;
}

}  // namespace

void skip_utf8_bom(std::istream& in) {
  static constexpr char kBom[] = "\xEF\xBB\xBF";
  char got[3] = {0, 0, 0};
  const std::streampos start = in.tellg();
  if (in.read(got, 3) && std::equal(got, got + 3, kBom)) return;
  in.clear();
  if (start != std::streampos(-1)) {
    in.seekg(start);
  } else {  // a stream that cannot seek: put back what was read
    for (std::streamsize i = in.gcount(); i > 0; --i) in.putback(got[i - 1]);
  }
}

Trace read_trace_csv(std::istream& in, const std::string& source) {
  skip_utf8_bom(in);
  Issues issues(source);
  Trace trace;
  std::array<std::optional<std::size_t>, kNumCols> index;  // field index of each known column
  std::size_t header_fields = 0;
  bool have_header = false;
  std::size_t line_no = 0, last_line = 0, rows = 0;
  std::optional<double> prev_t;
  std::size_t prev_t_line = 0;
  std::array<std::vector<double>*, kNumCols> out = {&trace.t_s,         &trace.u_wave_mps,
                                                    &trace.heading_rad, &trace.yaw_rate_radps,
                                                    &trace.nozzle_rad,  &trace.xi_over_lambda};
  std::string raw;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    last_line = line_no;
    const std::vector<std::string> fields = split_csv_line(line);

    if (!have_header) {
      have_header = true;
      header_fields = fields.size();
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const std::string_view h = fields[f];  // unquoted by split_csv_line
        for (int c = 0; c < kNumCols; ++c) {
          if (h != kColNames[c]) continue;
          if (index[c]) {
            issues.add(line_no, "column '" + std::string(h) + "' appears twice (fields " +
                                    std::to_string(*index[c] + 1) + " and " +
                                    std::to_string(f + 1) + ")");
          } else {
            index[c] = f;
          }
        }
      }
      for (int c = 0; c < kNumRequired; ++c) {
        if (!index[c]) {
          issues.add(line_no, "missing column '" + std::string(kColNames[c]) +
                                  "' (the header must name " + required_list() + ", in any order)");
        }
      }
      continue;
    }

    ++rows;
    if (fields.size() != header_fields) {
      issues.add(line_no, std::to_string(fields.size()) + " fields, but the header has " +
                              std::to_string(header_fields));
    }
    for (int c = 0; c < kNumCols; ++c) {
      if (!index[c] || *index[c] >= fields.size()) continue;
      const std::string_view text = fields[*index[c]];
      const std::optional<double> v = parse_number(text);
      if (!v) {
        issues.add(line_no,
                   std::string(kColNames[c]) + ": '" + std::string(text) + "' is not a number");
        continue;
      }
      if (!std::isfinite(*v)) {
        issues.add(line_no, std::string(kColNames[c]) + ": '" + std::string(text) +
                                "' is not a finite number");
        continue;
      }
      double value = *v;
      if (c == kHeading || c == kYawRate || c == kNozzle) value = deg_to_rad(value);
      out[c]->push_back(value);
      if (c == kT) {
        if (prev_t && !(value > *prev_t)) {
          issues.add(line_no, "t_s = " + std::string(text) + " is not greater than the " +
                                  "previous time on line " + std::to_string(prev_t_line) +
                                  " (time must increase)");
        }
        prev_t = value;
        prev_t_line = line_no;
      }
    }
  }
  if (!have_header) {
    issues.add(line_no + 1, "no header row: expected one naming " + required_list() +
                                " (and optionally xi_over_lambda)");
  } else if (rows < 3) {
    issues.add(last_line, std::to_string(rows) +
                              " data rows; at least 3 are needed (the yaw acceleration uses "
                              "central differences)");
  }
  issues.throw_if_any();
  return trace;
}

Trace read_trace_csv_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path, std::string("cannot open the trace file: ") + std::strerror(errno));
  return read_trace_csv(in, path);
}

}  // namespace broach::classify

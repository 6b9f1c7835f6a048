#pragma once
// Numbers as text and text as numbers, and the fields of a CSV line: one definition of
// each for every module. Header only, so that classify, which links nothing of the
// solver, shares it too.
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace broach {

/// The shortest decimal text that reads back as exactly `v` (std::to_chars): the same
/// double gives the same text on any platform ("0.06", "1e-07"); "nan", "inf", "-inf" for
/// the values that are not finite. For keys, hashes and files that are read back.
inline std::string exact_text(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// `v` as a stream writes it by default (six significant digits): for messages.
inline std::string short_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A whole field read as a double in the C locale (std::from_chars, an optional leading
/// '+'): nullopt for empty text, trailing characters or a number out of range. "nan" and
/// "inf" read as such; parse_finite refuses them.
inline std::optional<double> parse_number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

/// parse_number, finite values only.
inline std::optional<double> parse_finite(std::string_view s) {
  const std::optional<double> v = parse_number(s);
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}

/// `s` without the spaces, tabs, carriage returns and line feeds at either end.
inline std::string_view trim(std::string_view s) {
  constexpr std::string_view ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

/// The fields of one CSV line (RFC 4180): split at the commas outside double quotes, a
/// quoted field's "" read as one quote, each field trimmed of spaces, tabs and carriage
/// returns. An empty line is one empty field.
inline std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  for (auto& f : out) f = std::string(trim(f));
  return out;
}

/// `field` as a CSV field (RFC 4180): as it is, or in double quotes with every quote
/// doubled when it holds a comma, a quote or a line break. split_csv_line reads it back.
inline std::string csv_field(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  std::string o = "\"";
  for (char c : field) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

}  // namespace broach

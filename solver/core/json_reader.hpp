#pragma once
// Reads a JSON object field by field, recording every problem with its JSON path in an
// InputIssues list instead of stopping at the first. Units live in the key names
// (beam_m, heading_deg); callers convert degrees to radians once, here at the edge.
//
//   JsonReader r(j, "/hull", issues);
//   double B = r.number("beam_m", {.min = 0, .min_exclusive = true});
//   r.reject_unknown();   // any key not read is reported as unknown
#include <nlohmann/json_fwd.hpp>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "solver/core/input_error.hpp"

namespace broach {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
};

/// "> 0 and <= 3": the range as the messages state it.
std::string describe(const Range& r);
/// A finite value within the range.
bool in_range(double v, const Range& r);

/// Parses a JSON document (a case, a sweep spec, a corrections file). Malformed text, a
/// number out of the range of a double (1e400) and a key given twice in one object are
/// refused with InputError at "`source` line L column C", the message naming the JSON
/// path where the parser stood (and, for a repeated key, both lines).
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// `key` as one token of a JSON pointer (RFC 6901: "~" as "~0", "/" as "~1"), so that a
/// path names the key the user wrote even when the key holds a slash.
std::string json_pointer_token(const std::string& key);

class JsonReader {
 public:
  /// `path` is this object's JSON path ("" for the document root).
  JsonReader(const nlohmann::json& j, std::string path, InputIssues& issues);

  bool ok() const { return is_object_; }
  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }  ///< this object's JSON path
  std::string path_of(const std::string& key) const {
    return path_ + "/" + json_pointer_token(key);
  }
  const nlohmann::json& raw(const std::string& key);  ///< marks the key as read

  /// Required number in range; records an issue and returns NaN when missing or bad.
  double number(const std::string& key, Range range = {});
  /// Optional number: the default when absent, else checked like number().
  double number_or(const std::string& key, double fallback, Range range = {});
  int integer(const std::string& key, Range range = {});
  int integer_or(const std::string& key, int fallback, Range range = {});
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  /// One of the listed words.
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed);
  std::vector<double> numbers(const std::string& key, Range range = {});
  /// A nested object, or nullopt (issue recorded when required and absent).
  std::optional<JsonReader> object(const std::string& key, bool required = true);

  /// Records an issue for every key present in the object but never read.
  void reject_unknown();
  InputIssues& issues() { return *issues_; }

 private:
  bool check_range(const std::string& key, double v, const Range& r);
  const nlohmann::json* j_;
  std::string path_;
  InputIssues* issues_;
  bool is_object_;
  std::set<std::string> read_;
};

}  // namespace broach

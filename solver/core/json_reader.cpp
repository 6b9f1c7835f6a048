#include "solver/core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "solver/core/text.hpp"

namespace broach {

std::string json_pointer_token(const std::string& key) {
  std::string t;
  for (char ch : key) {
    if (ch == '~')
      t += "~0";
    else if (ch == '/')
      t += "~1";
    else
      t += ch;
  }
  return t;
}

namespace {

// "line L column C" of the byte at `byte` (nlohmann reports the position after the
// offending character).
std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + " column " + std::to_string(col > 1 ? col - 1 : col);
}

// nlohmann's own document builder, with the JSON path of the value being read kept beside
// it (for the messages) and every object's keys checked for repeats.
class PathTrackingSax : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
  using Base = nlohmann::detail::json_sax_dom_parser<nlohmann::json>;
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    std::map<std::string, std::size_t> keys;  // key -> byte where it was first seen
  };

 public:
  PathTrackingSax(nlohmann::json& root, const std::string& text, const std::string& source)
      : Base(root, true), text_(text), source_(source) {}

  bool null() { return done(Base::null()); }
  bool boolean(bool v) { return done(Base::boolean(v)); }
  bool number_integer(number_integer_t v) { return done(Base::number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) { return done(Base::number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) { return done(Base::number_float(v, s)); }
  bool string(string_t& v) { return done(Base::string(v)); }
  bool binary(binary_t& v) { return done(Base::binary(v)); }
  bool start_object(std::size_t n) {
    frames_.push_back({});
    return Base::start_object(n);
  }
  bool key(string_t& k) {
    Frame& f = frames_.back();
    const std::size_t here = key_position(k);
    if (const auto it = f.keys.find(k); it != f.keys.end()) {
      f.key = k;
      throw InputError(source_ + " " + line_column(text_, here),
                       "key \"" + k + "\" appears twice in one object (" +
                           line_column(text_, it->second) + " and here) at " + path() +
                           ": keep one");
    }
    f.keys.emplace(k, here);
    f.key = k;
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return done(Base::end_object());
  }
  bool start_array(std::size_t n) {
    frames_.push_back({true, 0, {}, {}});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return done(Base::end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> the tail.
    if (const auto colon = what.find("]"); colon != std::string::npos)
      what = what.substr(colon + 1);
    if (const auto colon = what.find(": ");
        what.find("parse error") != std::string::npos && colon != std::string::npos)
      what = what.substr(colon + 2);
    while (!what.empty() && what.front() == ' ') what.erase(what.begin());
    const bool overflow = what.find("number overflow") != std::string::npos;
    throw InputError(
        source_ + " " + line_column(text_, position),
        (overflow ? "number " + token + " is out of the range of a double, at " + path()
                  : "malformed JSON: " + what + (frames_.empty() ? "" : " (at " + path() + ")")));
  }

 private:
  // After a whole value: the next one in an array has the next index.
  bool done(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      p += '/';
      p += f.array ? std::to_string(f.index) : json_pointer_token(f.key);
    }
    return p.empty() ? "/" : p;
  }
  // The SAX interface gives no position for a key: the last occurrence of "key" before
  // the parser's position is where it stands.
  std::size_t key_position(const std::string& k) {
    const std::string quoted = nlohmann::json(k).dump();
    for (std::size_t at = text_.find(quoted, search_from_); at != std::string::npos;
         at = text_.find(quoted, at + 1)) {
      const std::size_t next = text_.find_first_not_of(" \t\r\n", at + quoted.size());
      if (next != std::string::npos && text_[next] == ':') {  // a key, not a string value
        search_from_ = next;
        return at + 1;
      }
    }
    return search_from_;
  }

  const std::string& text_;
  const std::string& source_;
  std::vector<Frame> frames_;
  std::size_t search_from_ = 0;
};

}  // namespace

std::string describe(const Range& r) {
  std::string lo = std::isfinite(r.min) ? (r.min_exclusive ? "> " : ">= ") + short_text(r.min) : "";
  std::string hi = std::isfinite(r.max) ? (r.max_exclusive ? "< " : "<= ") + short_text(r.max) : "";
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

bool in_range(double v, const Range& r) {
  const bool below = r.min_exclusive ? !(v > r.min) : !(v >= r.min);
  const bool above = r.max_exclusive ? !(v < r.max) : !(v <= r.max);
  return !below && !above && std::isfinite(v);
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  nlohmann::json j;
  PathTrackingSax sax(j, text, source);
  nlohmann::json::sax_parse(text, &sax);
  return j;
}

JsonReader::JsonReader(const nlohmann::json& j, std::string path, InputIssues& issues)
    : j_(&j), path_(std::move(path)), issues_(&issues), is_object_(j.is_object()) {
  if (!is_object_) issues_->add(path_.empty() ? "/" : path_, "expected a JSON object");
}

bool JsonReader::has(const std::string& key) const { return is_object_ && j_->contains(key); }

const nlohmann::json& JsonReader::raw(const std::string& key) {
  read_.insert(key);
  static const nlohmann::json null_json;
  return has(key) ? (*j_)[key] : null_json;
}

bool JsonReader::check_range(const std::string& key, double v, const Range& r) {
  if (!in_range(v, r)) {
    issues_->add(path_of(key), "value " + short_text(v) + " out of range: must be " + describe(r));
    return false;
  }
  return true;
}

double JsonReader::number(const std::string& key, Range range) {
  read_.insert(key);
  if (!has(key)) {
    if (is_object_) issues_->add(path_of(key), "missing required number");
    return std::nan("");
  }
  const auto& v = (*j_)[key];
  if (!v.is_number()) {
    issues_->add(path_of(key), "expected a number, got " + v.dump());
    return std::nan("");
  }
  const double d = v.get<double>();
  return check_range(key, d, range) ? d : std::nan("");
}

double JsonReader::number_or(const std::string& key, double fallback, Range range) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return number(key, range);
}

int JsonReader::integer(const std::string& key, Range range) {
  read_.insert(key);
  if (!has(key)) {
    if (is_object_) issues_->add(path_of(key), "missing required integer");
    return 0;
  }
  const auto& v = (*j_)[key];
  if (!v.is_number_integer()) {
    issues_->add(path_of(key), "expected an integer, got " + v.dump());
    return 0;
  }
  const auto d = v.get<long long>();
  return check_range(key, static_cast<double>(d), range) ? static_cast<int>(d) : 0;
}

int JsonReader::integer_or(const std::string& key, int fallback, Range range) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return integer(key, range);
}

bool JsonReader::boolean_or(const std::string& key, bool fallback) {
  read_.insert(key);
  if (!has(key)) return fallback;
  const auto& v = (*j_)[key];
  if (!v.is_boolean()) {
    issues_->add(path_of(key), "expected true or false, got " + v.dump());
    return fallback;
  }
  return v.get<bool>();
}

std::string JsonReader::string(const std::string& key) {
  read_.insert(key);
  if (!has(key)) {
    if (is_object_) issues_->add(path_of(key), "missing required string");
    return {};
  }
  const auto& v = (*j_)[key];
  if (!v.is_string()) {
    issues_->add(path_of(key), "expected a string, got " + v.dump());
    return {};
  }
  return v.get<std::string>();
}

std::string JsonReader::string_or(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return string(key);
}

std::string JsonReader::choice_or(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& allowed) {
  const std::string s = string_or(key, fallback);
  for (const auto& a : allowed)
    if (a == s) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  issues_->add(path_of(key), "unknown value \"" + s + "\": expected one of " + list);
  return fallback;
}

std::vector<double> JsonReader::numbers(const std::string& key, Range range) {
  read_.insert(key);
  std::vector<double> out;
  if (!has(key)) {
    if (is_object_) issues_->add(path_of(key), "missing required list of numbers");
    return out;
  }
  const auto& v = (*j_)[key];
  if (!v.is_array()) {
    issues_->add(path_of(key), "expected a list of numbers, got " + v.dump());
    return out;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = path_of(key) + "/" + std::to_string(i);
    if (!v[i].is_number()) {
      issues_->add(p, "expected a number, got " + v[i].dump());
      continue;
    }
    const double d = v[i].get<double>();
    const bool below = range.min_exclusive ? !(d > range.min) : !(d >= range.min);
    const bool above = range.max_exclusive ? !(d < range.max) : !(d <= range.max);
    if (below || above)
      issues_->add(p, "value " + short_text(d) + " out of range: must be " + describe(range));
    out.push_back(d);
  }
  return out;
}

std::optional<JsonReader> JsonReader::object(const std::string& key, bool required) {
  read_.insert(key);
  if (!has(key)) {
    if (required && is_object_) issues_->add(path_of(key), "missing required object");
    return std::nullopt;
  }
  return JsonReader((*j_)[key], path_of(key), *issues_);
}

void JsonReader::reject_unknown() {
  if (!is_object_) return;
  for (auto it = j_->begin(); it != j_->end(); ++it)
    if (!read_.count(it.key())) issues_->add(path_of(it.key()), "unknown key");
}

}  // namespace broach

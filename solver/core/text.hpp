#pragma once
// Numbers as text, one definition of each for every module. Header only, so that classify,
// which links nothing of the solver, shares it too.
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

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

}  // namespace broach

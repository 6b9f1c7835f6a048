#pragma once
// Bad input is collected, not thrown at the first problem: every issue keeps where it
// was found (a JSON path such as /hull/beam_m, a file line, a panel) and all of them
// are reported together, once, by main (exit code 2).
#include <stdexcept>
#include <string>
#include <vector>

namespace broach {

struct InputIssue {
  std::string where;    ///< JSON path ("/mass/KG_m"), "file.csv line 7", "mesh.stl panel 12", or a CLI option
  std::string message;  ///< what is wrong, and what was expected
};

/// Thrown once with every issue found. Caught in main: one line per issue, exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputIssue> issues);
  InputError(std::string where, std::string message);
  const std::vector<InputIssue>& issues() const { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

/// Collects issues while input is read; throw_if_any() throws one InputError with all.
class InputIssues {
 public:
  void add(std::string where, std::string message);
  void append(const InputError& e);
  bool empty() const { return issues_.empty(); }
  std::size_t size() const { return issues_.size(); }
  void throw_if_any() const;

 private:
  std::vector<InputIssue> issues_;
};

}  // namespace broach

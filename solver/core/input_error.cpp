#include "solver/core/input_error.hpp"

namespace broach {
namespace {
std::string summarise(const std::vector<InputIssue>& issues) {
  std::string s;
  for (const auto& i : issues) {
    if (!s.empty()) s += '\n';
    s += i.where + ": " + i.message;
  }
  return s;
}
}  // namespace

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(summarise(issues)), issues_(std::move(issues)) {}

InputError::InputError(std::string where, std::string message)
    : InputError(std::vector<InputIssue>{{std::move(where), std::move(message)}}) {}

void InputIssues::add(std::string where, std::string message) {
  issues_.push_back({std::move(where), std::move(message)});
}

void InputIssues::append(const InputError& e) {
  issues_.insert(issues_.end(), e.issues().begin(), e.issues().end());
}

void InputIssues::throw_if_any() const {
  if (!issues_.empty()) throw InputError(issues_);
}

}  // namespace broach

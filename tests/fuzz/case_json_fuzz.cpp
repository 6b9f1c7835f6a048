// Fuzz target: a case file (JSON text -> parse_case and every force-model section), as
// load_case reads it.
#include <nlohmann/json.hpp>
#include "solver/case.hpp"
#include "solver/core/json_reader.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  broach::fuzz::expect_only_input_errors([&] {
    const nlohmann::json j = broach::parse_json_text(broach::fuzz::text(data, size), "case.json");
    broach::InputIssues issues;
    broach::parse_case(j, issues);
    issues.throw_if_any();
  });
  return 0;
}

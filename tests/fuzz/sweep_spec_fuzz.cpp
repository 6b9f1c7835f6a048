// Fuzz target: a sweep spec (JSON text -> parse_spec, which reads the case it names: the
// seeds are the project's specs, relative to cases/sweeps).
#include "solver/core/json_reader.hpp"
#include "sweep/spec.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  broach::fuzz::expect_only_input_errors([&] {
    const nlohmann::json j = broach::parse_json_text(broach::fuzz::text(data, size), "spec.json");
    broach::InputIssues issues;
    const broach::sweep::SweepSpec s = broach::sweep::parse_spec(j, BROACH_SOURCE_DIR "/cases/sweeps", issues);
    issues.throw_if_any();
    (void)broach::sweep::job_count_problem(s);
  });
  return 0;
}

// Fuzz target: a measured-data CSV of the model-gap workflow (docs/measured-data.md), read
// as each of its test types.
#include "gap/measured_data.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = broach::fuzz::scratch_file(data, size, ".csv");
  for (const char* type : {"calm-water", "steady-drift", "heel", "sway-oscillation", "yaw-oscillation"}) {
    broach::fuzz::expect_only_input_errors([&] {
      broach::InputIssues issues;
      broach::gap::read_test_table(path, *broach::gap::parse_test_type(type), issues);
      issues.throw_if_any();
    });
  }
  return 0;
}

// Fuzz target: a measured trace CSV for `broach classify TRACE.csv`. The classify layer
// reports bad input as InputError (its own InputError, main() turns it into exit 2).
#include <sstream>

#include "classify/csv_trace.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  broach::fuzz::expect_only_input_errors([&] {
    std::istringstream in(broach::fuzz::text(data, size));
    try {
      broach::classify::read_trace_csv(in, "trace.csv");
    } catch (const broach::InputError&) {
    }
  });
  return 0;
}

#pragma once
// Runs the built broach executable (no shell: tests/spawn.hpp) and captures its exit code,
// stdout and stderr, for the end-to-end tests of the commands.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/spawn.hpp"

namespace broach::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

/// `args`: the words after `broach`, split as split_words splits them (quote a path with
/// spaces); run without a shell.
inline CliResult run_broach(const std::string& args) {
  std::vector<std::string> argv{BROACH_BINARY_DIR "/broach"};
  for (auto& w : split_words(args)) argv.push_back(std::move(w));
  const Ran ran = run(argv);
  return {ran.exit_code, ran.out, ran.err};
}

}  // namespace broach::testing

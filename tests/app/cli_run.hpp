#pragma once
// Running the broach executable from the app tests of classify, maps and compare: exit code,
// stdout and stderr, in a scratch folder named after the test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/spawn.hpp"

namespace broach::app::cli {

namespace fs = std::filesystem;

inline const std::string kBroach = BROACH_BINARY_DIR "/broach";
inline const std::string kCase = BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json";

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) { return testing::slurp_file(p); }

inline fs::path scratch(const std::string& group) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::path(BROACH_BINARY_DIR) / "test-scratch" / group /
               (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `broach ARGS` in `dir`, ARGS split as testing::split_words splits them (no shell).
inline CliResult broach(const fs::path& dir, const std::string& args) {
  std::vector<std::string> argv{kBroach};
  for (auto& w : testing::split_words(args)) argv.push_back(std::move(w));
  const testing::Ran ran = testing::run(argv, dir);
  return {ran.exit_code, ran.out, ran.err};
}

/// A tiny sweep on a coarse mesh (2 Fr x 2 lambda/L x 2 headings, 4 s runs) into dir/NAME.h5.
inline CliResult tiny_sweep(const fs::path& dir, const std::string& name,
                            const std::string& variant = "bare",
                            const std::string& Fr = "[0.3, 0.5]") {
  std::ofstream(dir / (name + ".json"))
      << R"({"description": "maps test", "case": ")" << kCase << R"(", "variants": [")" << variant
      << R"("],
      "grid": {"Fr": )"
      << Fr << R"(, "H_over_lambda": [0.06], "lambda_over_L": [1.0, 1.5], "heading_deg": [0, 20]},
      "run": {"duration_s": 4, "panels_along": 16}})";
  return broach(dir, "sweep " + name + ".json -o " + name + ".h5 -j2");
}

}  // namespace broach::app::cli

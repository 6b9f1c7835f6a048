// docs/results-format.md's Python reading example, run with Debian's h5py on a small
// sweep's output: on a finished (compacted) file and on an unfinished one whose runs are
// external links into OUT.h5.parts/.
#include <gtest/gtest.h>

#include "tests/spawn.hpp"

#include <cstdio>
#include <sstream>

#include "sweep/scheduler.hpp"
#include "sweep_test_util.hpp"

namespace broach::sweep::test {
namespace {

std::string python_example() {
  const std::string doc = read_text(BROACH_SOURCE_DIR "/docs/results-format.md");
  const auto section = doc.find("## Reading it");
  const auto start = doc.find("```python\n", section);
  const auto end = doc.find("```", start + 10);
  if (section == std::string::npos || start == std::string::npos || end == std::string::npos) return {};
  return doc.substr(start + 10, end - start - 10);
}

/// Runs the example on `h5`; its stdout, and the exit code in `code`.
std::string run_example(const fs::path& script, const fs::path& h5, int& code) {
  const broach::testing::Ran ran = broach::testing::run({"/usr/bin/python3", script.string(), h5.string()}, {}, true);
  code = ran.exit_code;
  return ran.out;
}

TEST(ResultsFormatDoc, PythonExampleReadsAFinishedAndAnUnfinishedStore) {
  if (broach::testing::run({"/usr/bin/python3", "-c", "import h5py"}).exit_code != 0)
    GTEST_SKIP() << "python3-h5py not installed";
  const auto d = scratch();
  const std::string code_text = python_example();
  ASSERT_FALSE(code_text.empty()) << "no python block under '## Reading it' in docs/results-format.md";
  write_text(d / "example.py", code_text);
  write_text(d / "spec.json", tiny_spec());
  std::ostringstream log;
  SweepOptions o;
  o.spec_file = d / "spec.json";
  o.output = d / "done.h5";
  o.threads = 2;
  o.log = &log;
  o.terminal = false;
  o.handle_signals = false;
  o.index_interval_s = 0;
  run_sweep(o);
  int code = -1;
  std::string out = run_example(d / "example.py", d / "done.h5", code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("complete"), std::string::npos) << out;
  EXPECT_NE(out.find("8 jobs"), std::string::npos) << out;
  EXPECT_NE(out.find("Fr 0.30 lambda/L 1.00 heading 20 deg: completed"), std::string::npos) << out;

  // Unfinished: 3 runs committed, then a (simulated) full disk. The file is an index.
  o.output = d / "sub" / "partial.h5";
  o.inject_disk_full_after = 3;
  EXPECT_THROW(run_sweep(o), StoreError);
  ASSERT_TRUE(fs::exists(d / "sub" / "partial.h5.parts"));
  out = run_example(d / "example.py", d / "sub" / "partial.h5", code);  // from another folder
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("running"), std::string::npos) << out;
  EXPECT_NE(out.find("'pending': 5"), std::string::npos) << out;
}

}  // namespace
}  // namespace broach::sweep::test

// `broach classify` end to end: a measured trace (CSV) and bad CSV input (exit 2, one message
// per problem with its line number), and a sweep's results store (labels into /summary, the
// file still readable).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace broach::app {
namespace {

using namespace cli;
using nlohmann::json;

const std::string kTraceArgs =
    " --celerity 5 --calm-speed 4.5 --heading-setpoint-deg 20 --nozzle-max-deg 23";

// docs/classify.md's example trace: surf-riding, a broach to starboard at t = 3 s, 29°.
const char* const kDocTrace =
    "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
    "0,5.0,37,1,23\n1,5.0,38,1,23\n2,5.0,39,1,23\n3,5.0,41,2,23\n4,5.0,44,3,23\n5,5.0,49,5,23\n";

TEST(ClassifyCli, MeasuredTraceGetsTheDocumentedLabelsAsJson) {
  const auto dir = scratch("classify_cli");
  std::ofstream(dir / "t.csv") << kDocTrace;
  const CliResult r = broach(dir, "classify t.csv --json" + kTraceArgs);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["surf"], "surf-riding");
  EXPECT_EQ(j["broach"], "broach");
  EXPECT_EQ(j["broach_side"], "starboard");
  EXPECT_DOUBLE_EQ(j["broach_time_s"].get<double>(), 3.0);
  EXPECT_NEAR(j["max_heading_dev_deg"].get<double>(), 29.0, 1e-9);
  for (const char* k : {"mean_speed_vs_celerity_pct", "mean_speed_vs_calm_pct"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(ClassifyCli, CsvMissingAColumnIsExitTwoNamingTheHeaderLine) {
  const auto dir = scratch("classify_cli");
  std::ofstream(dir / "t.csv")
      << "# measured at "
         "MARIN\nt_s,heading_deg,yaw_rate_deg_s,nozzle_deg\n0,20,0,0\n1,20,0,0\n2,20,0,0\n";
  const CliResult r = broach(dir, "classify t.csv" + kTraceArgs);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("t.csv line 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("u_wave_mps"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(ClassifyCli,
     CsvWithNonNumericValueAndNonIncreasingTimeGetsOneMessagePerProblemWithLineNumbers) {
  const auto dir = scratch("classify_cli");
  std::ofstream(dir / "t.csv") << "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
                                  "0,5.0,20,0,0\n"
                                  "1,fast,20,0,0\n"
                                  "2,5.0,20,0,0\n"
                                  "2,5.0,20,0,0\n"
                                  "3,5.0,20,0,0\n";
  const CliResult r = broach(dir, "classify t.csv --json" + kTraceArgs);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broach: error: t.csv line 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broach: error: t.csv line 5"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
}

// A results file that is empty or text (not HDF5) is named as such, exit 2, not read as a
// CSV trace that lacks --celerity.
TEST(ClassifyCli, EmptyOrTextResultsFileIsNamedAsNotHdf5) {
  const auto dir = scratch("classify_cli_not_h5");
  std::ofstream(dir / "empty.h5").close();
  std::ofstream(dir / "text.h5") << "hello\n";
  for (const char* f : {"empty.h5", "text.h5"}) {
    const CliResult r = broach(dir, std::string("classify ") + f);
    EXPECT_EQ(r.code, 2) << f;
    EXPECT_NE(r.err.find("HDF5"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("--celerity"), std::string::npos) << r.err;
  }
}

TEST(ClassifyCli, CsvWithoutCelerityIsExitTwoNamingTheOption) {
  const auto dir = scratch("classify_cli");
  std::ofstream(dir / "t.csv")
      << "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n0,5,0,0,0\n1,5,0,0,0\n2,5,0,0,0\n";
  const CliResult r = broach(dir, "classify t.csv --calm-speed 4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--celerity"), std::string::npos) << r.err;
  const CliResult bad = broach(dir, "classify t.csv --celerity -1 --calm-speed 4");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--celerity"), std::string::npos) << bad.err;
}

// The yaw acceleration at the onset (t = 3 s, ψ_dev = 21°) read over windows of different
// widths: r = 2, 2.5, 1.5 deg/s at t = 2, 3, 4 s reads −0.25 deg/s² over the default 1 s
// window ([2.5, 3.5] s: 2.25 → 2.0): marginal; over 4 s ([1, 5] s: 1 → 5 deg/s) +1 deg/s²:
// broach. A negative width is refused, exit 2, naming the option, with nothing on stdout.
TEST(ClassifyCli, OnsetWindowOptionDecidesTheLabelAndANegativeWidthIsExitTwo) {
  const auto dir = scratch("classify_cli");
  std::ofstream(dir / "t.csv") << "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
                                  "0,5.0,37,1,23\n1,5.0,38,1,23\n2,5.0,39,2,23\n"
                                  "3,5.0,41,2.5,23\n4,5.0,43,1.5,23\n5,5.0,46,5,23\n";
  CliResult r = broach(dir, "classify t.csv --json" + kTraceArgs);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["broach"], "marginal");
  EXPECT_DOUBLE_EQ(json::parse(r.out)["broach_time_s"].get<double>(), 3.0);
  r = broach(dir, "classify t.csv --json --onset-yaw-accel-window-s 4" + kTraceArgs);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["broach"], "broach");
  EXPECT_DOUBLE_EQ(json::parse(r.out)["broach_time_s"].get<double>(), 3.0);
  r = broach(dir, "classify t.csv --onset-yaw-accel-window-s -1" + kTraceArgs);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broach: error: --onset-yaw-accel-window-s"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// A tiny sweep labelled in place: every run in the JSON, the labels in /summary as further
// columns of the same length, and the file still a readable store (h5py, as the docs read it).
TEST(ClassifyCli, SweepStoreGetsItsLabelsInTheSummaryAndStaysReadable) {
  const auto dir = scratch("classify_cli");
  const CliResult s = tiny_sweep(dir, "tiny");
  ASSERT_EQ(s.code, 0) << s.err;
  const CliResult r = broach(dir, "classify tiny.h5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json a = json::parse(r.out);
  ASSERT_EQ(a.size(), 8u);
  for (const auto& e : a) {
    for (const char* k : {"variant", "Fr", "H_over_lambda", "lambda_over_L", "heading_deg",
                          "status", "surf", "broach", "max_heading_dev_deg", "broach_time_s",
                          "mean_speed_vs_celerity_pct", "mean_speed_vs_calm_pct"})
      EXPECT_TRUE(e.contains(k)) << k;
    EXPECT_TRUE(e["surf"].is_string()) << e.dump();
  }
  // A bad window is refused before the store is touched.
  const CliResult bad = broach(dir, "classify tiny.h5 --onset-yaw-accel-window-s -0.5");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--onset-yaw-accel-window-s"), std::string::npos) << bad.err;
  // Again (replaces the columns, with the window recorded among the thresholds), and the
  // text table.
  const CliResult again = broach(dir, "classify tiny.h5 --onset-yaw-accel-window-s 0.5");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("8 of 8 runs labelled"), std::string::npos) << again.out;
  EXPECT_FALSE(fs::exists(dir / "tiny.h5.outcomes.tmp"));
  std::ofstream(dir / "check.py")
      << "import h5py, sys\n"
         "with h5py.File('tiny.h5', 'r') as f:\n"
         "    s = f['summary']\n"
         "    n = len(s['job_id'])\n"
         "    surf = s['surf'].asstr()[...]\n"
         "    assert n == 8 and len(surf) == n, (n, len(surf))\n"
         "    assert all(x in ('none', 'marginal', 'surf-riding', 'wave-blocking', "
         "'overtaking') for x in surf), surf\n"
         "    assert len(s['max_heading_dev_deg'][...]) == n\n"
         "    import json\n"
         "    p = json.loads(s.attrs['classify_params'])\n"
         "    assert p['onset_yaw_accel_window_s'] == 0.5, p\n"
         "    for i in s['job_id'].asstr()[...]:\n"
         "        assert f['runs'][i]['trace'].shape[0] > 2\n"
         "print('ok')\n";
  const testing::Ran py = testing::run({"/usr/bin/python3", "check.py"}, dir, true);
  EXPECT_EQ(py.exit_code, 0) << py.out;
}

}  // namespace
}  // namespace broach::app

// The CSV trace reader: required columns in any order, extra columns allowed, degrees at the
// edge converted once; bad input (missing column, non-numeric value, non-increasing time,
// too few rows) reported all together, each with the file's own line number.
#include "classify/csv_trace.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "classify/outcome.hpp"
#include "synthetic_traces.hpp"

namespace broach::classify {
namespace {

constexpr double kDeg = kPi / 180.0;

Trace read(const std::string& text) {
  std::istringstream in(text);
  return read_trace_csv(in, "trace.csv");
}

std::vector<InputIssue> issues_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "expected a InputError";
  return {};
}

TEST(CsvTrace, ColumnsInAnyOrderWithExtrasAreReadAndConvertedToRadians) {
  const Trace tr = read(
      "nozzle_deg,t_s,comment,heading_deg,u_wave_mps,yaw_rate_deg_s,xi_over_lambda\n"
      "23,0.0,start,20,4.5,1.0,0.25\n"
      "23,0.1,,21,4.6,2.0,0.26\n"
      "-10,0.2,x y,22.5,4.7,-3.0,0.27\r\n");
  ASSERT_EQ(tr.size(), 3u);
  EXPECT_DOUBLE_EQ(tr.t_s[2], 0.2);
  EXPECT_DOUBLE_EQ(tr.u_wave_mps[1], 4.6);
  EXPECT_DOUBLE_EQ(tr.heading_rad[2], 22.5 * kDeg);
  EXPECT_DOUBLE_EQ(tr.yaw_rate_radps[2], -3.0 * kDeg);
  EXPECT_DOUBLE_EQ(tr.nozzle_rad[2], -10.0 * kDeg);
  ASSERT_TRUE(tr.has_xi());
  EXPECT_DOUBLE_EQ(tr.xi_over_lambda[0], 0.25);
}

TEST(CsvTrace, XiColumnIsOptional) {
  const Trace tr = read(
      "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
      "0,4,0,0,0\n1,4,0,0,0\n2,4,0,0,0\n");
  EXPECT_EQ(tr.size(), 3u);
  EXPECT_FALSE(tr.has_xi());
}

TEST(CsvTrace, MissingColumnIsReportedOnTheHeaderLine) {
  const auto issues = issues_of(
      "t_s,u_wave_mps,heading_deg,nozzle_deg\n"
      "0,4,0,0\n1,4,0,0\n2,4,0,0\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "trace.csv line 1");
  EXPECT_NE(issues[0].message.find("missing column 'yaw_rate_deg_s'"), std::string::npos);
}

TEST(CsvTrace, NonNumericValueIsReportedWithItsLineAndColumn) {
  // Comment and blank lines keep their numbers: the bad value sits on line 5 of the file.
  const auto issues = issues_of(
      "# measured at sea\n"
      "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
      "0,4,0,0,0\n"
      "\n"
      "1,4,abc,0,0\n"
      "2,4,0,0,0\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "trace.csv line 5");
  EXPECT_EQ(issues[0].message, "heading_deg: 'abc' is not a number");
}

TEST(CsvTrace, NonIncreasingTimeIsReportedWithBothLines) {
  const auto issues = issues_of(
      "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
      "0,4,0,0,0\n1,4,0,0,0\n1,4,0,0,0\n2,4,0,0,0\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "trace.csv line 4");
  EXPECT_NE(issues[0].message.find("not greater than the previous time on line 3"),
            std::string::npos);
}

TEST(CsvTrace, TooFewRowsIsAnError) {
  // Three samples at least: the yaw acceleration needs a central difference.
  const auto issues =
      issues_of("t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n0,4,0,0,0\n1,4,0,0,0\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "trace.csv line 3");
  EXPECT_NE(issues[0].message.find("2 data rows"), std::string::npos);
  EXPECT_EQ(issues_of("").at(0).message.find("no header row"), 0u);
}

TEST(CsvTrace, EveryProblemIsReportedAtOnce) {
  // Missing column, wrong field count, a non-finite value and backwards time, in one throw.
  const auto issues = issues_of(
      "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s\n"  // line 1: no nozzle_deg
      "0,4,0,0\n"
      "1,4,0\n"        // line 3: 3 fields
      "2,nan,0,0\n"    // line 4: not finite
      "1.5,4,0,0\n");  // line 5: time goes back
  std::vector<std::string> where;
  for (const auto& i : issues) where.push_back(i.where);
  EXPECT_EQ(where, (std::vector<std::string>{"trace.csv line 1", "trace.csv line 3",
                                             "trace.csv line 4", "trace.csv line 5"}));
}

TEST(CsvTrace, ErrorsBeyondTheCapAreCounted) {
  std::string text = "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n";
  for (int i = 0; i < 60; ++i) text += std::to_string(i) + ",x,0,0,0\n";
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), kMaxCsvIssues + 1);
  EXPECT_EQ(issues.back().message, "and 10 more problems");
}

TEST(CsvTrace, UnreadableFileIsAnError) {
  try {
    read_trace_csv_file("/nonexistent/trace.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).where, "/nonexistent/trace.csv");
  }
}

TEST(CsvTrace, FileRoundTripClassifiesAMeasuredBroach) {
  // A measured run written in degrees: ψ_dev = 0.5 t² deg past a 20° setpoint, yaw rate
  // t deg/s, nozzle at 23°: read back and labelled a broach to starboard at t = 6.4 s.
  const auto path = std::filesystem::path(BROACH_BINARY_DIR) / "classify_csv_trace_test.csv";
  {
    std::ofstream f(path);
    f << "t_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n";
    for (int i = 0; i <= 100; ++i) {
      const double t = 0.1 * i;
      f << t << ",5," << 20 + 0.5 * t * t << "," << t << ",23\n";
    }
  }
  const Trace tr = read_trace_csv_file(path.string());
  std::filesystem::remove(path);
  const OutcomeSummary s = summarize(classify_trace(tr, testing::base_params()));
  EXPECT_EQ(s.broach, "broach");
  EXPECT_EQ(*s.broach_side, "starboard");
  EXPECT_NEAR(*s.broach_time_s, 6.4, 1e-9);
}

}  // namespace
}  // namespace broach::classify

namespace broach::classify {
namespace {

// Spreadsheets save CSV with a UTF-8 byte-order mark: the first column still reads t_s.
TEST(CsvTrace, Utf8ByteOrderMarkBeforeTheHeaderIsSkipped) {
  const Trace tr = read(
      "\xEF\xBB\xBFt_s,u_wave_mps,heading_deg,yaw_rate_deg_s,nozzle_deg\n"
      "0.0,4.5,20,1.0,23\n0.1,4.6,21,2.0,23\n0.2,4.7,22,3.0,23\n");
  ASSERT_EQ(tr.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(tr.u_wave_mps[2], 4.7);
}

}  // namespace
}  // namespace broach::classify

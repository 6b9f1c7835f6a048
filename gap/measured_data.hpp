#pragma once
// The measured-data format of the model-gap workflow (docs/measured-data.md): one CSV file
// per test type in a folder, named after the test type, with the paper's non-dimensional
// forces (section 4):
//
//   calm-water.csv        Fr,resistance_N,trim_deg,sinkage_m
//   steady-drift.csv      Fr,beta_deg,phi_deg,Xp,Yp,Kp,Np
//   heel.csv              Fr,phi_deg,Yp,Kp,Np
//   sway-oscillation.csv  Fr,omega_rad_s,amplitude,Yp_amp,Yp_phase_deg,Np_amp,Np_phase_deg
//   yaw-oscillation.csv   (as sway-oscillation; amplitude in m for sway, deg for yaw)
//
// X' = X/(1/2 rho U^2 B L), Y' likewise, K' = K/(1/2 rho U^2 B^2 L), N' = N/(1/2 rho U^2 B L^2),
// U the towing speed Fr sqrt(g Lpp), L = Lpp, B = B_wl at rest. Each measured column may
// have an uncertainty column "<name>_unc" (one standard deviation, same unit). Lines that
// start with '#' are comments (the captive tests write their provenance there).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solver/core/input_error.hpp"

namespace broach::gap {

enum class TestType { calm_water, steady_drift, heel, sway_oscillation, yaw_oscillation };

/// "calm-water", "steady-drift", "heel", "sway-oscillation", "yaw-oscillation".
std::string_view test_name(TestType t);
std::optional<TestType> parse_test_type(std::string_view name);
const std::vector<TestType>& all_test_types();
/// "calm-water, steady-drift, ..." for messages.
std::string test_type_list();
bool is_oscillation(TestType t);

/// The prescribed conditions of a point (Fr, beta_deg, ...), in file-format order.
const std::vector<std::string>& input_columns(TestType t);
/// The input a test's results are read against (Fr, beta_deg, phi_deg, omega_rad_s).
std::string abscissa_column(TestType t);
/// The measured quantities (resistance_N, ..., Xp, Yp, ...), in file-format order.
const std::vector<std::string>& value_columns(TestType t);
/// The fewest points a file must hold to enter a fit (3: a slope and its scatter).
constexpr int kMinPoints = 3;

struct TestPoint {
  std::vector<double> inputs;  ///< as input_columns()
  std::vector<double> values;  ///< as value_columns()
  std::vector<double> unc;     ///< as value_columns(); NaN where the file gives none
  int line = 0;                ///< line in the file (1-based), 0 if not read from a file
};

struct TestTable {
  TestType type = TestType::calm_water;
  std::vector<TestPoint> points;
  std::vector<std::string> comments;  ///< the '#' lines, without the '#'
  std::filesystem::path file;         ///< where it was read from (empty if made in memory)

  double input(std::size_t point, std::string_view column) const;
  double value(std::size_t point, std::string_view column) const;
};

/// Reads one file of `type`; every problem recorded in `issues` as "<file> line N".
TestTable read_test_table(const std::filesystem::path& file, TestType type, InputIssues& issues);

/// Every *.csv of `dir` (each must be named after a test type); InputError with every
/// problem of every file (unknown test type, unknown or missing column, non-numeric or
/// out-of-range value, fewer than kMinPoints points), each naming its file and line.
std::vector<TestTable> read_measured_dir(const std::filesystem::path& dir);

/// Writes the format read_test_table() reads; `with_unc` adds every "_unc" column.
void write_test_table(const std::filesystem::path& file, const TestTable& t, bool with_unc);

}  // namespace broach::gap

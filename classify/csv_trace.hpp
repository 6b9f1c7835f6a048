#pragma once
// A trace from a CSV file, for measured free-running tests (`broach classify TRACE.csv`).
//
// One header row naming the columns, then one row per sample, comma-separated. Required
// columns, in any order: t_s, u_wave_mps (speed along the wave direction), heading_deg
// (heading χ from the wave direction, positive to starboard), yaw_rate_deg_s (positive bow
// to starboard), nozzle_deg (positive turns the bow to port: the same sign as the deviation
// counteracts it). Optional: xi_over_lambda. Other columns are allowed and ignored (their
// values are not checked). Blank lines and lines starting with '#' are skipped. Degrees are
// converted to radians here, once.
//
// Errors are collected, not thrown at the first: a missing or duplicated column, a row with
// the wrong number of fields, a value that is not a finite number, a time not greater than
// the previous row's, fewer than 3 data rows. Each carries "<source> line <n>" (the file's
// own line numbers, header included) and all are thrown together as one InputError (the
// first kMaxCsvIssues, then a count of the rest).
#include <cstddef>
#include <istream>
#include <string>

#include "classify/trace.hpp"

namespace broach::classify {

inline constexpr std::size_t kMaxCsvIssues = 50;

/// Skips a UTF-8 byte-order mark at the start of `in` (spreadsheets write one), so the
/// first column's name reads as written. Every CSV reader calls it first.
void skip_utf8_bom(std::istream& in);

/// Reads a whole CSV trace from `in`; `source` names it in errors ("trace.csv").
Trace read_trace_csv(std::istream& in, const std::string& source);

/// Opens and reads `path` (named as given in errors). InputError if it cannot be opened.
Trace read_trace_csv_file(const std::string& path);

}  // namespace broach::classify

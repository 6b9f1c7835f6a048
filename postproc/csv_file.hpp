#pragma once
// The CSV files of broach maps and broach compare: written whole or not at all.
#include <filesystem>
#include <string>
#include <vector>

namespace broach::postproc {

/// Writes a CSV (header + rows, each field quoted as csv_field quotes it), creating the
/// file's folder if needed; the file appears whole (written beside it and renamed) or not
/// at all, an earlier one kept.
void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows);
/// A number as a CSV field: its exact text, or empty for NaN and infinities.
std::string field(double v);

}  // namespace broach::postproc

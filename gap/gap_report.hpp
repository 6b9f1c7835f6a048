#pragma once
// The model-gap workflow's outputs (docs/model-gap.md): the result as JSON, the report
// folder (report.md, gap.json, points.csv and the plots of scripts/plot_gap.py) and the
// corrections file of the effects it named.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "gap/model_gap.hpp"

namespace broach::gap {

/// {"gap_before","gap_after","heldout_before","heldout_after","effects":[...]} plus the
/// parts, the candidates and the notes.
nlohmann::json gap_json(const GapResult& r);

/// Writes out_dir/{report.md, gap.json, points.csv} and, if python3 with matplotlib runs,
/// the PNG plots (scripts/plot_gap.py); returns the report path. `plot_script` empty:
/// no plots.
std::filesystem::path write_gap_report(const GapResult& r, const std::filesystem::path& out_dir,
                                       const std::string& case_label, const std::filesystem::path& corrections_file,
                                       const std::filesystem::path& plot_script);

/// The corrections file of the winner (save_corrections_file format); a form-factor change
/// is stated in its description (the file format has no key for it).
void save_gap_corrections(const GapResult& r, const std::filesystem::path& file, const std::string& description);

}  // namespace broach::gap

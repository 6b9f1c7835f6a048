#include "postproc/csv_file.hpp"

#include <cmath>

#include "solver/core/text.hpp"
#include "solver/output_file.hpp"

namespace broach::postproc {
namespace fs = std::filesystem;

void write_csv(const fs::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  write_file_atomically(file, [&](std::ostream& out) {
    const auto put = [&](const std::vector<std::string>& r) {
      for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << csv_field(r[i]);
      out << "\n";
    };
    put(header);
    for (const auto& r : rows) put(r);
  });
}

std::string field(double v) { return std::isfinite(v) ? exact_text(v) : ""; }

}  // namespace broach::postproc

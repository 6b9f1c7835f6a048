#pragma once
// The report of `broach hull`: rows of named quantities per column (a variant, or a mesh
// file), printed as text tables or as JSON from the same rows, so the two cannot disagree.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "solver/geometry/hydrostatics.hpp"

namespace broach::app {

using ojson = nlohmann::ordered_json;

// One quantity of the report: the same rows drive the text table and the JSON keys, so
// the two cannot disagree. A key that appears in two sections is written to JSON once.
struct Row {
  std::string label;
  std::string unit;
  std::string key;
  int precision;
  std::vector<double> values;  // one per column (variant)
  std::string note;
};
struct Section {
  std::string title;
  std::vector<Row> rows;
};

struct Report {
  std::vector<std::string> columns;  // variant names (case) or the mesh's file name
  std::vector<std::string> header;   // free text lines above the tables (text output)
  std::vector<ojson> meta;           // per column: leading JSON keys (names, frame, ...)
  std::vector<Section> sections;
  // GZ curve, per column: (heel, GZ, trim); empty in mesh mode.
  std::vector<std::vector<GZPoint>> gz;
  std::vector<std::string> exported;  // per column: the exported file, or empty
};

/// The report as JSON: one object per column, keyed by column name when `keyed_by_column`
/// (case mode), else the single column's object (mesh mode).
void print_json(const Report& rep, bool keyed_by_column, std::ostream& out);
/// The report as text: the header lines, each section's table, the GZ curve, the exports.
void print_text(const Report& rep, std::ostream& out);

}  // namespace broach::app

#pragma once
// Every run of a sweep with its labels: the classifier applied to the store's traces
// (classify_store), or the labels `broach classify` wrote into the store's summary
// (load_outcomes). postproc reads the store and classify only.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "classify/outcome.hpp"
#include "postproc/run_params.hpp"
#include "sweep/store.hpp"
#include "sweep/store_outcomes.hpp"

namespace broach::postproc {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One summary row of a sweep (a grid point of one variant) and its outcome.
struct Cell {
  std::size_t row = 0;  ///< position in the store's summary
  std::string job_id;
  sweep::RunPoint point;
  std::optional<RunStatus> status;  ///< the run's status; nullopt: pending (sweep::status_text)
  bool on_grid = true;  ///< a grid point of the spec; false for a refinement run (refine.hpp)
  bool labelled = false;
  std::string surf, broach, broach_side;  ///< label names (classify), "" when unlabelled
  std::string note;                       ///< why unlabelled
  double max_heading_dev_deg = kNaN, broach_time_s = kNaN;
  double mean_speed_vs_celerity_pct = kNaN, mean_speed_vs_calm_pct = kNaN, mean_speed_mps = kNaN;
  double peak_speed_over_celerity = kNaN, xi_over_lambda = kNaN;
  long long wave_encounters = -1;
  double celerity_mps = kNaN, calm_speed_mps = kNaN;
};

/// A classified sweep: the store's header and one cell per summary row (job order).
struct SweepOutcomes {
  std::filesystem::path file;
  sweep::StoreHeader header;
  std::vector<Cell> cells;
  bool from_store = false;  ///< labels read from the summary (else classified in memory)
};

/// The classifier's input from a stored run, channels found by name: t, u_wave, yaw
/// (heading χ from the wave direction), yaw_rate_e (dψ/dt), nozzle, xi_over_lambda
/// (optional). InputError naming the missing channels.
classify::Trace trace_from_run(const sweep::RunRecord& run,
                               const std::vector<std::string>& channel_names);

/// The cell of a run from its classified outcome.
void fill_cell(Cell& cell, const classify::Outcome& outcome,
               const classify::ClassifyParams& params);

/// Classifies every finished run of `store` (traces read one at a time). A run that cannot
/// be classified (no trace, too few samples) stays unlabelled with the reason in `note`.
SweepOutcomes classify_store(const std::filesystem::path& store,
                             const classify::ClassifyParams& thresholds = {});

/// The labels `broach classify` stored, if every finished run has one; else classifies
/// in memory (classify_store).
SweepOutcomes load_outcomes(const std::filesystem::path& store,
                            const classify::ClassifyParams& thresholds = {});

/// Columns for sweep::write_outcomes, and back.
sweep::OutcomeColumns to_columns(const std::vector<Cell>& cells);
/// The thresholds as JSON text (stored with the labels).
std::string thresholds_json(const classify::ClassifyParams& thresholds);

}  // namespace broach::postproc

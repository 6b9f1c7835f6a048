#pragma once
// The outcome of one run: both labels and the metrics of Figures 13–16, as plain values.
// classify carries no JSON (it links broach_options only): the app serialises an
// OutcomeSummary, whose field names are the JSON keys of docs/classify.md ("Summary and
// JSON keys"), in degrees at the edge.
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "classify/broaching.hpp"
#include "classify/params.hpp"
#include "classify/surf_riding.hpp"
#include "classify/trace.hpp"

namespace broach::classify {

enum class EncounterSource { xi_over_lambda, speed };
std::string_view name(EncounterSource source);  ///< "xi_over_lambda", "speed"

struct Metrics {
  double max_abs_heading_dev_rad = 0.0;     ///< max |ψ_dev| over the whole run
  double max_heading_dev_rad = 0.0;         ///< ψ_dev (signed) at that sample
  double max_heading_dev_time_s = 0.0;      ///< first sample where it occurs
  double mean_speed_mps = 0.0;              ///< ū over the settled part (as SurfResult)
  double mean_speed_vs_celerity_pct = 0.0;  ///< 100 (ū − c) / c   (Figure 13)
  double mean_speed_vs_calm_pct = 0.0;      ///< 100 (ū − U0) / U0 (Figure 14)
  std::optional<double> xi_over_lambda;     ///< where captured and ξ/λ is known, in [0, 1)
  /// Crests that passed G over the whole run (net count, see wave_encounters below).
  std::optional<long> wave_encounters;
  std::optional<EncounterSource> encounters_from;
};

/// Crests passing G over the run, net: how many whole wavelengths the relative position
/// x = ξ/λ (unwrapped) crosses between its first and last samples (integers in (x0, x1]
/// or [x1, x0)), so jitter about a crest counts nothing. From ξ/λ when the trace has it;
/// else, when params.wavelength_m is set, from x1 − x0 = ∫ (c − u_wave) dt / λ with the
/// crest at G at the start (as in the paper's runs); else absent.
std::pair<std::optional<long>, std::optional<EncounterSource>> wave_encounters(
    const Trace& trace, const ClassifyParams& params);

struct Outcome {
  SurfResult surf;
  BroachResult broach;
  Metrics metrics;
  std::string status;  ///< Trace::status, unchanged
};

/// Both labels and every metric. Throws one InputError with every problem of the trace and
/// of the parameters.
Outcome classify_trace(const Trace& trace, const ClassifyParams& params);

/// The outcome at the edge: names and degrees, one field per JSON key of docs/classify.md
/// (plus a few).
struct OutcomeSummary {
  std::string_view surf;                        ///< name(SurfLabel)
  std::string_view broach;                      ///< name(BroachLabel)
  std::optional<std::string_view> broach_side;  ///< "port" / "starboard"; absent for none
  double max_heading_dev_deg = 0.0;     ///< max |ψ_dev|, deg (the contours of Figs 15–16)
  std::optional<double> broach_time_s;  ///< onset of the broach label (broach or marginal)
  double mean_speed_vs_celerity_pct = 0.0;
  double mean_speed_vs_calm_pct = 0.0;
  double mean_speed_mps = 0.0;
  std::optional<double> xi_over_lambda;
  std::optional<long> wave_encounters;
  std::string status;  ///< Outcome::status
};
/// The label names are views of static strings: the summary outlives the outcome.
OutcomeSummary summarize(const Outcome& outcome);

}  // namespace broach::classify

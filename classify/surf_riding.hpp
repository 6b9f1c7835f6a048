#pragma once
// Surf-riding, Table 3 and the text of section 5.1 of the paper, judged over the settled
// part of a trace. The rules, in the order they are applied (docs/classify.md):
//   captured  = |ū − c| ≤ capture_mean_tol·c
//               and |u − c| ≤ capture_band·c at every settled sample
//               and (no ξ/λ, or max − min of unwrapped ξ/λ ≤ xi_constancy_tol)
//   captured and U0 ≤ c            → surf-riding   (initially slower, accelerated to c)
//   captured and U0 > c            → wave-blocking (initially faster, held back at c)
//   ū > (1 + capture_mean_tol)·c   → overtaking    (keeps moving faster than the waves)
//   max u ≥ marginal_surf_fraction·c → marginal    (reaches 0.9 c, waves still overtake)
//   otherwise                      → none
// ū is the time average (trapezoidal rule) of u_wave over the settled part.
#include <cstddef>
#include <optional>
#include <string_view>

#include "classify/params.hpp"
#include "classify/trace.hpp"

namespace broach::classify {

enum class SurfLabel { none, marginal, surf_riding, wave_blocking, overtaking };

/// "none", "marginal", "surf-riding", "wave-blocking", "overtaking".
std::string_view name(SurfLabel label);
std::optional<SurfLabel> surf_label_from_name(std::string_view name);

/// The settled part: samples [first, size). At least the last two samples.
struct SettledPart {
  std::size_t first = 0;
  double start_s = 0.0;  ///< t_s[first]
};
SettledPart settled_part(const Trace& trace, const ClassifyParams& params);

struct SurfResult {
  SurfLabel label = SurfLabel::none;
  bool captured = false;
  bool used_xi = false;              ///< false: judged from the speed alone (no ξ/λ in the trace)
  double settled_start_s = 0.0;      ///< where the settled part begins
  double mean_speed_mps = 0.0;       ///< ū over the settled part
  double peak_speed_mps = 0.0;       ///< max u over the settled part
  double max_speed_error_mps = 0.0;  ///< max |u − c| over the settled part
  std::optional<double> xi_range;    ///< max − min of unwrapped ξ/λ over the settled part
  /// Mean ξ/λ over the settled part, wrapped to [0, 1); only when captured and ξ/λ is known.
  std::optional<double> xi_over_lambda;
};

/// Throws InputError if the trace or the parameters are invalid.
SurfResult classify_surf(const Trace& trace, const ClassifyParams& params);

}  // namespace broach::classify

#pragma once
// Internal helpers shared by the classifier's translation units; not part of the API.
#include <cstddef>
#include <vector>

#include "classify/params.hpp"
#include "classify/trace.hpp"

namespace broach::classify::detail {

/// Throws one InputError with every problem of the trace and of the parameters.
void require_valid(const Trace& trace, const ClassifyParams& params);

/// Time average of v over samples [first, size) by the trapezoidal rule:
/// (1 / (t_end − t_first)) Σ ½ (v_i + v_{i−1}) (t_i − t_{i−1}). Needs first ≤ size − 2.
double time_mean(const std::vector<double>& t, const std::vector<double>& v, std::size_t first);

}  // namespace broach::classify::detail

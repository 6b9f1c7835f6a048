#pragma once
// The interior waterplane lid of the irregular-frequency removal (frequency_domain.hpp,
// "irregular_frequency_lid"): source panels in z = 0 that fill each waterline loop of the
// mean wetted surface.
#include <cstddef>
#include <vector>

#include "solver/radiation/rankine_source.hpp"

namespace broach::radiation {

/// The lid of the interior waterplane for the irregular-frequency removal: for each
/// waterline loop (open edges of `body` in |z| ≤ z_tol), rings of the loop scaled about its
/// centroid, spaced h: `panel_size` (m), or the loop's mean edge length if 0, enlarged
/// until the loop's lid has at most `max_panels` panels (0: no limit). The loop is
/// resampled at spacing h (the vertex nearest each station, symmetric about y = 0 when the
/// loop is); at the mean edge length every vertex is kept. Throws std::invalid_argument if
/// a loop is not star-shaped about its centroid.
std::vector<SourcePanel> waterplane_lid(const std::vector<SourcePanel>& body, double z_tol,
                                        double panel_size = 0.0, std::size_t max_panels = 0);

}  // namespace broach::radiation

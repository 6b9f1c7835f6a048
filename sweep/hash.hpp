#pragma once
// The sweep's hashes are the solver's (solver/hash.hpp): the hydrodynamic database keys
// its hulls with the same FNV-1a. Re-exported here for the sweep's own code.
#include "solver/hash.hpp"

namespace broach::sweep {

using broach::exact_text;
using broach::fnv1a64;
using broach::hex64;

}  // namespace broach::sweep

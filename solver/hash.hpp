#pragma once
// FNV-1a, 64 bits (Fowler, Noll, Vo): h = (h XOR byte) * 0x100000001b3 from the offset
// basis 0xcbf29ce484222325. Defined on bytes, so it is the same on every platform. Not a
// cryptographic hash: it only has to tell apart the few thousand jobs of a sweep and
// notice a changed case file or hull mesh (collision odds ~ n^2 / 2^65, about 1e-12 for 8000 jobs).
#include <cstdint>
#include <string>
#include <string_view>

#include "solver/core/text.hpp"  // exact_text, which keys are built from

namespace broach {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);
/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

}  // namespace broach

// Seeds: every random stream in a run is derived from the run seed and the name of its role
// ("world", "sensing", "comm", ...), never from instance names or order of creation. So two
// pipelines run with the same seed see the same obstacle layout and the same noise draws (paired
// comparisons), and changing one stream's consumer does not shift another stream.
#pragma once

#include <cstdint>
#include <string>

namespace foresight {

/// splitmix64 of the run seed combined with a 64-bit FNV-1a hash of `role`.
std::uint64_t derive_seed(std::uint64_t run_seed, const std::string& role);

}  // namespace foresight

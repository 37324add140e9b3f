#include "runtime/seeds.hpp"

#include "runtime/fnv1a.hpp"

namespace foresight {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t derive_seed(std::uint64_t run_seed, const std::string& role) {
  return splitmix64(run_seed ^ splitmix64(fnv1a(kFnv1aOffset, role)));
}

}  // namespace foresight

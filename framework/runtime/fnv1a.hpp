// 64-bit FNV-1a: the one hash of bytes the host uses to tell inputs apart (a seed's role, a
// bench's fingerprint, a plugin library's bytes, a run's input digest). Not cryptographic: it
// separates inputs that differ, it does not defend against forged ones.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace foresight {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;

/// `hash` continued over the `size` bytes at `bytes`.
inline std::uint64_t fnv1a(std::uint64_t hash, const char* bytes, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// `hash` continued over `text`.
inline std::uint64_t fnv1a(std::uint64_t hash, std::string_view text) {
  return fnv1a(hash, text.data(), text.size());
}

}  // namespace foresight

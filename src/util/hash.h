// hash.h: the project's one hash, FNV-1a 64-bit, over strings or the bytes of plain values.
//
// Used for config and terrain-set hashes (manifest.json), journal record checks, run seeds and the
// determinism hash of a run record. Stable across platforms of the same endianness.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace hop {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

/// FNV-1a over `n` bytes at `p`, continuing from h.
std::uint64_t fnv1a(const void* p, std::size_t n, std::uint64_t h = kFnvOffset);
/// FNV-1a hash of bytes (continuing from h), and the same as 16 hex digits.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = kFnvOffset);
std::string fnv1a_hex(const std::string& bytes);
/// A 64-bit value as 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

/// An incremental FNV-1a over the bytes of trivially copyable values.
struct Fnv {
  std::uint64_t h = kFnvOffset;
  template <class T>
  void add(const T& v) {
    h = fnv1a(&v, sizeof v, h);
  }
};

}  // namespace hop

// hash.h: the project's one hash, FNV-1a 64-bit, over strings or the bytes of plain values.
//
// Two offset bases. Integrity hashes — config and terrain-set hashes and file hashes in
// manifest.json, journal record checks — are the standard FNV-1a (basis 14695981039346656037).
// Seeds — of terrains' start jitter, stride-chaos surrogates, boundary bootstraps — keep the basis
// hopbench has always drawn them with (1469598103934665603, a digit short of the standard one), so
// that every batch's runs stay what they were; they are seeds, not checks, and are named so
// (seed_hash). Stable across platforms of the same endianness.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace hop {

/// FNV-1a's standard 64-bit offset basis and prime.
constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
/// The basis of seed_hash, and of the integrity hashes of batches made before hash scheme 2
/// (manifest.json "hash_scheme" absent): a digit short of kFnvOffset.
constexpr std::uint64_t kSeedBasis = 1469598103934665603ull;

/// FNV-1a over `n` bytes at `p`, continuing from h.
std::uint64_t fnv1a(const void* p, std::size_t n, std::uint64_t h = kFnvOffset);
/// FNV-1a hash of bytes (continuing from h), and the same as 16 hex digits.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = kFnvOffset);
std::string fnv1a_hex(const std::string& bytes, std::uint64_t basis = kFnvOffset);
/// A 64-bit value as 16 lowercase hex digits.
std::string hex64(std::uint64_t v);
/// The seed of a named random stream: FNV-1a of `key` from kSeedBasis.
std::uint64_t seed_hash(const std::string& key);

/// An incremental FNV-1a over the bytes of trivially copyable values.
struct Fnv {
  std::uint64_t h = kFnvOffset;
  template <class T>
  void add(const T& v) {
    h = fnv1a(&v, sizeof v, h);
  }
};

}  // namespace hop

// hash.cpp: FNV-1a.
#include "util/hash.h"

#include <cstdio>

namespace hop {

std::uint64_t fnv1a(const void* p, std::size_t n, std::uint64_t h) {
  const unsigned char* c = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * kFnvPrime;
  return h;
}

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h) { return fnv1a(bytes.data(), bytes.size(), h); }

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string fnv1a_hex(const std::string& bytes, std::uint64_t basis) { return hex64(fnv1a(bytes, basis)); }

std::uint64_t seed_hash(const std::string& key) { return fnv1a(key, kSeedBasis); }

}  // namespace hop

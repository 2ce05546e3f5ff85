// A 128-bit content hash for cache keys (not cryptographic): two independent
// 64-bit lanes over 8-byte words, so hashing a 256^3 volume takes
// milliseconds. Cache files also store their full key text, so a collision
// would be detected, not served.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace pdvr
{

class ContentHash
{
public:
  void Add(const void* data, size_t bytes);
  void Add(const std::string& text);
  void Add(double v) { this->Add(&v, sizeof v); }
  void Add(long long v) { this->Add(&v, sizeof v); }
  // 32 hex digits.
  std::string Hex() const;

private:
  uint64_t A = 0x9e3779b97f4a7c15ULL;
  uint64_t B = 0xc2b2ae3d27d4eb4fULL;
  uint64_t Length = 0;
};

} // namespace pdvr

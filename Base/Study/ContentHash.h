// SHA-256 over a sequence of fields, for cache keys. Each Add is one field,
// framed by its length, so ("ab", "c") and ("a", "bc") differ. A voxel hash
// is part of a render-cache key: a collision would serve another volume's
// image, so the hash is a standard one (OpenSSL's SHA-256, about 0.5-2 GB/s
// here) rather than a home-made mix; the cache files also keep the whole
// key text and compare it on every load.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace pdvr
{

class ContentHash
{
public:
  ContentHash();
  ~ContentHash();
  ContentHash(const ContentHash& other);
  ContentHash& operator=(const ContentHash& other);

  void Add(const void* data, size_t bytes);
  void Add(const std::string& text);
  void Add(double v) { this->Add(&v, sizeof v); }
  void Add(long long v) { this->Add(&v, sizeof v); }
  // The SHA-256 of everything added so far, as 64 lower-case hex digits
  // (more may be added afterwards).
  std::string Hex() const;

private:
  struct Context;
  std::unique_ptr<Context> State;
};

// SHA-256 of bytes as 64 hex digits (no framing): for checks against the
// standard's test vectors.
std::string Sha256Hex(const void* data, size_t bytes);

} // namespace pdvr

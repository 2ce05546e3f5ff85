#include "ContentHash.h"

#include <cstdio>
#include <cstring>

namespace pdvr
{

namespace
{
// splitmix64's finalizer: every input bit affects every output bit.
inline uint64_t Mix(uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}

void ContentHash::Add(const void* data, size_t bytes)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= bytes; i += 8)
  {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    this->A = Mix(this->A ^ w) + 0x632be59bd9b4e019ULL;
    this->B = Mix(this->B + w * 0xff51afd7ed558ccdULL) ^ (this->B >> 17);
  }
  if (i < bytes)
  {
    uint64_t w = 0;
    std::memcpy(&w, p + i, bytes - i);
    w ^= static_cast<uint64_t>(bytes - i) << 56;
    this->A = Mix(this->A ^ w) + 0x632be59bd9b4e019ULL;
    this->B = Mix(this->B + w * 0xff51afd7ed558ccdULL) ^ (this->B >> 17);
  }
  this->Length += bytes;
  // Separate consecutive Add calls ("ab","c" differs from "a","bc").
  this->A = Mix(this->A ^ (this->Length * 0x9e3779b97f4a7c15ULL));
  this->B = Mix(this->B + this->Length);
}

void ContentHash::Add(const std::string& text)
{
  this->Add(text.data(), text.size());
}

std::string ContentHash::Hex() const
{
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(Mix(this->A ^ this->Length)),
    static_cast<unsigned long long>(Mix(this->B + this->A)));
  return buf;
}

} // namespace pdvr

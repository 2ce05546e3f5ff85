// Private to Base/IO's volume-header checks (VolumeHeaders.cxx and
// MetaImageHeader.cxx): the text and file helpers both use.
#pragma once

#include "VolumeHeaders.h"

#include <cstdint>
#include <sstream>
#include <string>

namespace pdvr
{
namespace headers
{

std::string Trim(const std::string& s);
std::string Upper(std::string s);
std::string Lower(std::string s);
bool EndsWith(const std::string& s, const char* tail);
// A positive integer of at most 18 digits (so products are checked, never
// parsed into overflow).
bool PositiveInt(const std::string& t, long long& v);
std::string ReadDims(std::istringstream& in, long long dims[3], const char* what);
// a * b, false on overflow past 2^63.
bool Mul(std::uint64_t a, std::uint64_t b, std::uint64_t& r);
bool FileSize(const std::string& path, std::uint64_t& size);
// Half the physical memory (16 GiB when it cannot be read): the limit a
// check applies when its caller gives none.
std::uint64_t DefaultMemoryLimit();
// The first `limit` bytes of a file.
std::string Head(const std::string& path, size_t limit);

// A .mhd/.mha file: its header, its data file found as MetaIO finds it, and
// the payload they promise (MetaImageHeader.cxx).
std::string CheckMetaImageFile(const std::string& path, std::uint64_t headerFileSize, std::uint64_t memoryLimit);

} // namespace headers
} // namespace pdvr

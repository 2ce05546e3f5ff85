#include "VolumeHeaders.h"
#include "NumberText.h"
#include "RawVolume.h"
#include "VolumeHeadersInternal.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace pdvr
{

namespace headers
{
std::string Trim(const std::string& s)
{
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a])))
  {
    ++a;
  }
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1])))
  {
    --b;
  }
  return s.substr(a, b - a);
}

std::string Upper(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return s;
}

// A positive integer of at most 18 digits (so products are checked, never
// parsed into overflow).
bool PositiveInt(const std::string& t, long long& v)
{
  if (t.empty() || t.size() > 18 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
  {
    return false;
  }
  return ParseInteger(t, v) && v > 0;
}

std::string ReadDims(std::istringstream& in, long long dims[3], const char* what)
{
  std::string a[3];
  if (!(in >> a[0] >> a[1] >> a[2]))
  {
    return std::string(what) + " needs three sizes";
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!PositiveInt(a[k], dims[k]))
    {
      return std::string(what) + " '" + a[k] + "' is not a positive integer of at most 18 digits";
    }
  }
  return std::string();
}

// a * b, false on overflow past 2^63.
bool Mul(std::uint64_t a, std::uint64_t b, std::uint64_t& r)
{
  if (a != 0 && b > (std::uint64_t(1) << 63) / a)
  {
    return false;
  }
  r = a * b;
  return true;
}

bool FileSize(const std::string& path, std::uint64_t& size)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
  {
    return false;
  }
  size = static_cast<std::uint64_t>(st.st_size);
  return true;
}

std::string Head(const std::string& path, size_t limit)
{
  std::ifstream in(path, std::ios::binary);
  std::string text(limit, '\0');
  in.read(&text[0], static_cast<std::streamsize>(limit));
  text.resize(static_cast<size_t>(in.gcount()));
  return text;
}

std::uint64_t DefaultMemoryLimit()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<std::uint64_t>(pages) * pageSize / 2 : (1ull << 34);
}

std::string Lower(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

bool EndsWith(const std::string& s, const char* tail)
{
  const size_t n = std::strlen(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

} // namespace headers

using namespace headers;

namespace
{

int VtkTypeBytes(const std::string& t)
{
  static const std::pair<const char*, int> types[] = { { "bit", 1 }, { "unsigned_char", 1 }, { "char", 1 },
    { "unsigned_short", 2 }, { "short", 2 }, { "unsigned_int", 4 }, { "int", 4 }, { "unsigned_long", 8 },
    { "long", 8 }, { "float", 4 }, { "double", 8 }, { "vtktypeint64", 8 }, { "vtktypeuint64", 8 } };
  for (const auto& p : types)
  {
    if (t == p.first)
    {
      return p.second;
    }
  }
  return 0;
}
}


std::string ParseLegacyVtkHeader(const std::string& text, VolumeHeader* h)
{
  *h = VolumeHeader();
  std::istringstream lines(text);
  std::string line;
  std::uint64_t offset = 0;
  int n = 0;
  bool haveDims = false, haveScalars = false;
  long long points = -1;
  while (std::getline(lines, line))
  {
    offset += line.size() + 1;
    const std::string t = Trim(line);
    if (n >= 2 && t.empty())
    {
      continue; // blank lines after the title (VTK's reader skips them)
    }
    ++n;
    if (n == 1)
    {
      if (t.rfind("# vtk DataFile", 0) != 0)
      {
        return "not a legacy VTK file (the first line must start with '# vtk DataFile')";
      }
      continue;
    }
    if (n == 2)
    {
      continue; // title
    }
    if (n == 3)
    {
      if (Upper(t) != "BINARY" && Upper(t) != "ASCII")
      {
        return "legacy VTK line 3 must be ASCII or BINARY, not '" + t.substr(0, 40) + "'";
      }
      h->Binary = Upper(t) == "BINARY";
      continue;
    }
    std::istringstream in(t);
    std::string word;
    in >> word;
    word = Upper(word);
    if (word == "DATASET")
    {
      std::string kind;
      in >> kind;
      if (Upper(kind) != "STRUCTURED_POINTS")
      {
        return "legacy VTK DATASET '" + kind + "' is not STRUCTURED_POINTS (a volume)";
      }
    }
    else if (word == "DIMENSIONS")
    {
      const std::string err = ReadDims(in, h->Dims, "legacy VTK DIMENSIONS");
      if (!err.empty())
      {
        return err;
      }
      haveDims = true;
    }
    else if (word == "POINT_DATA")
    {
      std::string v;
      in >> v;
      if (!PositiveInt(v, points))
      {
        return "legacy VTK POINT_DATA '" + v + "' is not a positive count";
      }
    }
    else if (word == "SCALARS")
    {
      std::string name, type, comps;
      in >> name >> type >> comps;
      h->ScalarBytes = VtkTypeBytes(type);
      if (!h->ScalarBytes)
      {
        return "legacy VTK SCALARS type '" + type + "' is not a scalar type";
      }
      long long c = 1;
      if (!comps.empty() && (!PositiveInt(comps, c) || c > 4))
      {
        return "legacy VTK SCALARS components '" + comps + "' must be 1..4";
      }
      h->Components = static_cast<int>(c);
      haveScalars = true;
    }
    else if (word == "LOOKUP_TABLE")
    {
      h->HeaderBytes = offset;
      break;
    }
  }
  if (!haveDims)
  {
    return "legacy VTK header has no DIMENSIONS";
  }
  if (!haveScalars)
  {
    return "legacy VTK header has no SCALARS";
  }
  std::uint64_t voxels = 0, xy = 0;
  if (Mul(h->Dims[0], h->Dims[1], xy) && Mul(xy, h->Dims[2], voxels) && points >= 0 &&
    static_cast<std::uint64_t>(points) != voxels)
  {
    return "legacy VTK POINT_DATA " + std::to_string(points) + " differs from DIMENSIONS " +
      std::to_string(h->Dims[0]) + " x " + std::to_string(h->Dims[1]) + " x " + std::to_string(h->Dims[2]);
  }
  return std::string();
}

std::string ParseSlcHeader(const std::string& text, VolumeHeader* h)
{
  *h = VolumeHeader();
  std::istringstream in(text);
  std::string magic, a[4];
  if (!(in >> magic) || magic != "11111")
  {
    return "not an SLC file (it must start with the magic number 11111)";
  }
  if (!(in >> a[0] >> a[1] >> a[2] >> a[3]))
  {
    return "SLC header must give 'x y z bits' after the magic number";
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!PositiveInt(a[k], h->Dims[k]))
    {
      return "SLC size '" + a[k] + "' is not a positive integer of at most 18 digits";
    }
  }
  if (a[3] != "8")
  {
    return "SLC bits per voxel '" + a[3] + "' must be 8";
  }
  h->ScalarBytes = 1;
  double sp[3];
  long long codes[4];
  if (!(in >> sp[0] >> sp[1] >> sp[2] >> codes[0] >> codes[1] >> codes[2] >> codes[3]))
  {
    return "SLC header needs three spacings and four codes after the sizes";
  }
  h->Compressed = codes[3] != 0; // run-length encoded slices
  return std::string();
}

std::string CheckPayload(const VolumeHeader& h, std::uint64_t available, std::uint64_t memoryLimit, bool exact)
{
  std::uint64_t xy = 0, voxels = 0, values = 0, bytes = 0, asDoubles = 0;
  if (!Mul(h.Dims[0], h.Dims[1], xy) || !Mul(xy, h.Dims[2], voxels) || !Mul(voxels, h.Components, values) ||
    !Mul(values, h.ScalarBytes, bytes) || !Mul(voxels, 8, asDoubles))
  {
    TextStream msg;
    msg << "the header's size " << h.Dims[0] << " x " << h.Dims[1] << " x " << h.Dims[2]
        << " overflows 64-bit arithmetic";
    return msg.str();
  }
  if (memoryLimit && asDoubles > memoryLimit)
  {
    TextStream msg;
    msg << "the header's " << h.Dims[0] << " x " << h.Dims[1] << " x " << h.Dims[2] << " voxels need "
        << asDoubles / (1024 * 1024) << " MiB as doubles, more than the " << memoryLimit / (1024 * 1024)
        << " MiB allowed";
    return msg.str();
  }
  if (h.SeveralFiles)
  {
    return std::string();
  }
  if (!h.Binary)
  {
    // Each ASCII value takes a character, and each but the last a separator.
    if (values > available / 2 + (available & 1))
    {
      TextStream msg;
      msg << "the header promises " << values << " ASCII values but the file holds only " << available
          << " bytes (truncated)";
      return msg.str();
    }
    return std::string();
  }
  if (h.Compressed)
  {
    if (h.CompressedBytes == 0)
    {
      return available > 0 ? std::string() : "the compressed payload is empty";
    }
    if (available < h.CompressedBytes || (exact && available != h.CompressedBytes))
    {
      TextStream msg;
      msg << "the header's CompressedDataSize promises " << h.CompressedBytes << " bytes but the file holds "
          << available << (available < h.CompressedBytes ? " (truncated)" : " (not this header's data)");
      return msg.str();
    }
    return std::string();
  }
  if (available < bytes || (exact && !h.PayloadAtEnd && available != bytes))
  {
    TextStream msg;
    msg << "the header promises " << bytes << " bytes of voxels but the file holds " << available
        << (available < bytes ? " (truncated)" : " (not this header's data)");
    return msg.str();
  }
  return std::string();
}


std::string CheckVolumeFile(const std::string& path, std::uint64_t memoryLimit)
{
  if (memoryLimit == 0)
  {
    memoryLimit = DefaultMemoryLimit();
  }
  std::uint64_t size = 0;
  if (!FileSize(path, size))
  {
    return path + " does not exist or is not a regular file";
  }
  const std::string lower = Lower(path);
  VolumeHeader h;
  std::string err;
  if (EndsWith(lower, ".mhd") || EndsWith(lower, ".mha"))
  {
    err = CheckMetaImageFile(path, size, memoryLimit);
  }
  else if (EndsWith(lower, ".vtk"))
  {
    err = ParseLegacyVtkHeader(Head(path, 1 << 16), &h);
    if (err.empty())
    {
      err = CheckPayload(h, size >= h.HeaderBytes ? size - h.HeaderBytes : 0, memoryLimit, false);
    }
  }
  else if (EndsWith(lower, ".dat") || EndsWith(lower, ".raw") || EndsWith(lower, ".raw.gz"))
  {
    RawVolumeLayout layout;
    return DescribeRawVolume(path, memoryLimit, &layout);
  }
  else if (EndsWith(lower, ".slc"))
  {
    err = ParseSlcHeader(Head(path, 4096), &h);
    if (err.empty())
    {
      // Uncompressed slices hold x*y bytes each after the header and icon.
      err = CheckPayload(h, size, memoryLimit, false);
    }
  }
  return err.empty() ? err : path + ": " + err;
}

} // namespace pdvr

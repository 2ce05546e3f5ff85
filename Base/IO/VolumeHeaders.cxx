#include "VolumeHeaders.h"
#include "NumberText.h"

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

namespace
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
  v = std::stoll(t);
  return v > 0;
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

// Element types VTK's MetaImage reader maps to a VTK type, with MetaIO's
// element sizes (the _ARRAY names are its synonyms). MET_LONG and MET_ULONG
// are 4 bytes to MetaIO but VTK_LONG (8 on LP64) to VTK, which then reads
// garbage; VTK refuses the LONG_LONG types.
int MetaTypeBytes(const std::string& t, std::string& why)
{
  static const std::pair<const char*, int> types[] = { { "MET_UCHAR", 1 }, { "MET_CHAR", 1 }, { "MET_USHORT", 2 },
    { "MET_SHORT", 2 }, { "MET_UINT", 4 }, { "MET_INT", 4 }, { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 },
    { "MET_UCHAR_ARRAY", 1 }, { "MET_CHAR_ARRAY", 1 }, { "MET_USHORT_ARRAY", 2 }, { "MET_SHORT_ARRAY", 2 },
    { "MET_UINT_ARRAY", 4 }, { "MET_INT_ARRAY", 4 } };
  for (const auto& p : types)
  {
    if (t == p.first)
    {
      return p.second;
    }
  }
  if (t.rfind("MET_LONG", 0) == 0 || t.rfind("MET_ULONG", 0) == 0)
  {
    why = t.find("LONG_LONG") != std::string::npos ? " (VTK's MetaImage reader does not read it)"
                                                   : " (VTK's MetaImage reader reads it wrongly: MetaIO's 4-byte "
                                                     "elements into 8-byte longs; use MET_INT or MET_UINT)";
  }
  return 0;
}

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

// MetaIO's booleans: true when the value starts with T, t or 1.
bool MetaTrue(const std::string& v)
{
  return !v.empty() && (v[0] == 'T' || v[0] == 't' || v[0] == '1');
}

// The only spellings of LOCAL MetaIO takes; any other is a file name.
bool MetaLocal(const std::string& file)
{
  return file == "LOCAL" || file == "Local" || file == "local";
}

// Keys whose values MetaIO sizes by NDims: before NDims it refuses the file.
bool MetaSizedByNDims(const std::string& key)
{
  static const char* keys[] = { "DimSize", "ElementSpacing", "ElementSize", "Position", "Origin", "Offset",
    "ImagePosition", "TransformMatrix", "Rotation", "Orientation", "CenterOfRotation", "SequenceID" };
  return std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return key == k; });
}

// The keys that matter here, to say so when MetaIO skips a miscased one.
bool MetaPayloadKeyMiscased(const std::string& key)
{
  static const char* keys[] = { "NDims", "DimSize", "ElementType", "ElementDataFile", "HeaderSize",
    "ElementNumberOfChannels", "BinaryData", "CompressedData", "CompressedDataSize" };
  return std::any_of(
    std::begin(keys), std::end(keys), [&](const char* k) { return key != k && Upper(key) == Upper(k); });
}

// HeaderSize is an int to MetaIO: -1, or a byte count to skip.
std::string ReadMetaHeaderSize(const std::string& value, VolumeHeader* h)
{
  long long n = 0;
  if (value == "-1")
  {
    h->PayloadAtEnd = true;
    h->SkipBytes = 0;
  }
  else if (value == "0" || (PositiveInt(value, n) && n <= std::numeric_limits<int>::max()))
  {
    h->PayloadAtEnd = false;
    h->SkipBytes = static_cast<std::uint64_t>(n);
  }
  else
  {
    return "MetaImage HeaderSize '" + value + "' must be -1 (the payload ends the file) or a byte count 0.." +
      std::to_string(std::numeric_limits<int>::max());
  }
  return std::string();
}

// Where the payload is, for a compressed one: MetaIO inflates the whole data
// file (header included, HeaderSize ignored) unless CompressedDataSize says
// how much to read, and for HeaderSize = -1 seeks back by the inflated size.
std::string CheckMetaCompression(const VolumeHeader& h)
{
  if (!h.Compressed || h.SeveralFiles)
  {
    return std::string();
  }
  if (h.PayloadAtEnd)
  {
    return "MetaImage HeaderSize = -1 cannot locate compressed data (MetaIO seeks back by the uncompressed size)";
  }
  if (h.CompressedBytes == 0 && MetaLocal(h.DataFile))
  {
    return "MetaImage compressed LOCAL data needs CompressedDataSize (without it MetaIO inflates the whole file, "
           "header included)";
  }
  if (h.CompressedBytes == 0 && h.SkipBytes > 0)
  {
    return "MetaImage HeaderSize with compressed data needs CompressedDataSize (without it MetaIO inflates the "
           "whole file from its first byte)";
  }
  return std::string();
}

// What the keys before ElementDataFile have said so far.
struct MetaKeys
{
  long long NDims = 0;
  bool HaveDims = false, HaveType = false, Compressed = false;
  std::string Miscased; // a payload key MetaIO skips for its case
};

std::string ReadMetaDimSize(const std::string& value, long long ndims, VolumeHeader* h)
{
  std::istringstream in(value);
  h->Dims[1] = h->Dims[2] = 1;
  for (long long k = 0; k < ndims; ++k)
  {
    std::string a;
    if (!(in >> a))
    {
      return "MetaImage DimSize '" + value + "' needs " + std::to_string(ndims) + " sizes (NDims = " +
        std::to_string(ndims) + ")";
    }
    if (!PositiveInt(a, h->Dims[k]))
    {
      return "MetaImage DimSize '" + a + "' is not a positive integer of at most 18 digits";
    }
  }
  return std::string();
}

// One 'Key = Value' line before ElementDataFile; keys MetaIO knows but that
// do not move or size the payload are accepted unread, as are unknown ones.
std::string ReadMetaKey(const std::string& key, const std::string& value, MetaKeys& k, VolumeHeader* h)
{
  if (MetaSizedByNDims(key) && k.NDims == 0)
  {
    return "MetaImage " + key + " comes before NDims (MetaIO needs NDims first)";
  }
  long long n = 0;
  std::string why;
  if (key == "NDims")
  {
    if (!PositiveInt(value, k.NDims) || k.NDims > 3)
    {
      return "MetaImage NDims '" + value + "' must be 1, 2 or 3 (what VTK's reader reads)";
    }
  }
  else if (key == "DimSize")
  {
    k.HaveDims = true;
    return ReadMetaDimSize(value, k.NDims, h);
  }
  else if (key == "ElementType")
  {
    h->ScalarBytes = MetaTypeBytes(value, why);
    if (!h->ScalarBytes)
    {
      return "MetaImage ElementType '" + value + "' is not a scalar type this tool reads" + why;
    }
    k.HaveType = true;
  }
  else if (key == "ElementNumberOfChannels")
  {
    if (!PositiveInt(value, n) || n > 64)
    {
      return "MetaImage ElementNumberOfChannels '" + value + "' must be 1..64";
    }
    h->Components = static_cast<int>(n);
  }
  else if (key == "HeaderSize")
  {
    return ReadMetaHeaderSize(value, h);
  }
  else if (key == "CompressedData")
  {
    k.Compressed = MetaTrue(value);
  }
  else if (key == "CompressedDataSize")
  {
    if (value != "0" && !PositiveInt(value, n))
    {
      return "MetaImage CompressedDataSize '" + value + "' is not a byte count of at most 18 digits";
    }
    h->CompressedBytes = static_cast<std::uint64_t>(n);
  }
  else if (key == "BinaryData")
  {
    h->Binary = MetaTrue(value);
  }
  else if (k.Miscased.empty() && MetaPayloadKeyMiscased(key))
  {
    k.Miscased = key;
  }
  return std::string();
}
}

std::string ParseMetaImageHeader(const std::string& text, VolumeHeader* h)
{
  *h = VolumeHeader();
  std::istringstream lines(text);
  std::string line;
  MetaKeys k;
  bool haveFile = false;
  std::uint64_t offset = 0;
  while (std::getline(lines, line))
  {
    offset += line.size() + 1;
    // The key runs to the first '=' or ':'; the value starts after every
    // separator and blank that follow it (MetaIO's reading).
    const size_t sep = line.find_first_of("=:");
    if (sep == std::string::npos)
    {
      if (Trim(line).empty())
      {
        continue;
      }
      return "MetaImage header line '" + Trim(line).substr(0, 60) + "' is not 'Key = Value'";
    }
    const std::string key = Trim(line.substr(0, sep));
    const size_t start = line.find_first_not_of("=: \t", sep);
    const std::string value = start == std::string::npos ? std::string() : Trim(line.substr(start));
    if (key == "ElementDataFile")
    {
      // The last key MetaIO reads: a LOCAL payload (or LIST of files)
      // starts on the next line.
      h->DataFile = value;
      h->HeaderBytes = offset;
      haveFile = true;
      break;
    }
    const std::string err = ReadMetaKey(key, value, k, h);
    if (!err.empty())
    {
      return err;
    }
  }
  const std::string hint =
    k.Miscased.empty() ? std::string() : " (MetaIO's keys are case-sensitive: it skips '" + k.Miscased + "')";
  if (!k.HaveDims)
  {
    return "MetaImage header has no DimSize" + hint;
  }
  if (!k.HaveType)
  {
    return "MetaImage header has no ElementType" + hint;
  }
  if (!haveFile || h->DataFile.empty())
  {
    return "MetaImage header has no ElementDataFile" + hint;
  }
  h->Compressed = k.Compressed && h->Binary; // MetaIO reads ASCII as ASCII whatever CompressedData says
  h->SeveralFiles =
    !MetaLocal(h->DataFile) && (h->DataFile.rfind("LIST", 0) == 0 || h->DataFile.find('%') != std::string::npos);
  return CheckMetaCompression(*h);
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

namespace
{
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

// MetaIO reads the header up to ElementDataFile; longer headers are not
// volumes this tool expects.
const size_t kMetaHeaderLimit = 1 << 16;

// The data file, as MetaIO finds it: relative to the header's folder, else
// with .gz or .Z appended (then compressed, whatever the header says).
bool FindMetaDataFile(const std::string& path, VolumeHeader& h, std::string& data, std::uint64_t& size)
{
  const size_t slash = path.find_last_of('/');
  const bool full = h.DataFile[0] == '/' || h.DataFile[0] == '~';
  data = full || slash == std::string::npos ? h.DataFile : path.substr(0, slash + 1) + h.DataFile;
  if (FileSize(data, size))
  {
    return true;
  }
  for (const char* tail : { ".gz", ".Z" })
  {
    if (FileSize(data + tail, size))
    {
      h.Compressed = h.Binary = true;
      data += tail;
      return true;
    }
  }
  return false;
}

std::string CheckMetaImageFile(const std::string& path, std::uint64_t headerFileSize, std::uint64_t memoryLimit)
{
  const std::string text = Head(path, kMetaHeaderLimit);
  VolumeHeader h;
  std::string err = ParseMetaImageHeader(text, &h);
  if (!err.empty())
  {
    return text.size() == kMetaHeaderLimit ? err + " in its first 64 KiB (a longer header is not read)" : err;
  }
  if (h.SeveralFiles)
  {
    return CheckPayload(h, 0, memoryLimit, true); // sizes and memory only
  }
  const bool local = MetaLocal(h.DataFile);
  std::string data = path;
  std::uint64_t size = headerFileSize;
  if (!local)
  {
    if (!FindMetaDataFile(path, h, data, size))
    {
      return "its ElementDataFile " + data + " does not exist";
    }
    err = CheckMetaCompression(h); // .gz found: compressed after all
    if (!err.empty())
    {
      return err;
    }
  }
  // HeaderSize > 0 counts from the start of the data file, even LOCAL.
  std::uint64_t start = local ? h.HeaderBytes : 0;
  if (h.SkipBytes > 0)
  {
    TextStream msg;
    if (h.SkipBytes > size)
    {
      msg << "its HeaderSize " << h.SkipBytes << " is larger than " << data << " (" << size << " bytes)";
      return msg.str();
    }
    if (local && h.SkipBytes < h.HeaderBytes)
    {
      msg << "its HeaderSize " << h.SkipBytes << " starts the payload inside the header text (" << h.HeaderBytes
          << " bytes)";
      return msg.str();
    }
    start = h.SkipBytes;
  }
  if (h.Compressed && h.CompressedBytes == 0)
  {
    start = 0; // the whole file is inflated
  }
  // HeaderSize = -1: the payload is the last bytes; with LOCAL they must
  // not reach into the header text.
  return CheckPayload(h, size >= start ? size - start : 0, memoryLimit, true);
}
}

std::string CheckVolumeFile(const std::string& path, std::uint64_t memoryLimit)
{
  if (memoryLimit == 0)
  {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    memoryLimit = pages > 0 && pageSize > 0 ? static_cast<std::uint64_t>(pages) * pageSize / 2 : (1ull << 34);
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

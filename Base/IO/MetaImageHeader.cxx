// MetaImage headers (.mhd/.mha) as VTK's MetaIO reads them, and the check of
// a MetaImage file's payload against its header (VolumeHeaders.h).
#include "VolumeHeaders.h"
#include "NumberText.h"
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

using namespace headers;

namespace
{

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

namespace headers
{

// MetaIO reads the header up to ElementDataFile; longer headers are not
// volumes this tool expects.
const size_t kMetaHeaderLimit = 1 << 16;

// The data file, as MetaIO finds it: relative to the header's folder, else
// with .gz or .Z appended (then compressed, whatever the header says).
static bool FindMetaDataFile(const std::string& path, VolumeHeader& h, std::string& data, std::uint64_t& size)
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
} // namespace headers

} // namespace pdvr

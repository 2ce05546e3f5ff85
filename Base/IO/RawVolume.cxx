#include "RawVolume.h"
#include "NumberText.h"
#include "VolumeHeaders.h"
#include "VolumeHeadersInternal.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <regex>
#include <sstream>
#include <vector>

namespace pdvr
{

using namespace headers;

int RawScalarBytes(RawScalar t)
{
  switch (t)
  {
    case RawScalar::UInt8:
    case RawScalar::Int8:
      return 1;
    case RawScalar::UInt16:
    case RawScalar::Int16:
      return 2;
    case RawScalar::UInt32:
    case RawScalar::Int32:
    case RawScalar::Float32:
      return 4;
    case RawScalar::Float64:
      return 8;
  }
  return 0;
}

namespace
{

// Voreen's and Inviwo's format names (upper case) and the file-name types.
bool ScalarFromName(const std::string& upper, RawScalar& t)
{
  static const std::pair<const char*, RawScalar> names[] = { { "UCHAR", RawScalar::UInt8 },
    { "UINT8", RawScalar::UInt8 }, { "CHAR", RawScalar::Int8 }, { "INT8", RawScalar::Int8 },
    { "USHORT", RawScalar::UInt16 }, { "UINT16", RawScalar::UInt16 }, { "USHORT_12", RawScalar::UInt16 },
    { "SHORT", RawScalar::Int16 }, { "INT16", RawScalar::Int16 }, { "UINT", RawScalar::UInt32 },
    { "UINT32", RawScalar::UInt32 }, { "INT", RawScalar::Int32 }, { "INT32", RawScalar::Int32 },
    { "FLOAT", RawScalar::Float32 }, { "FLOAT32", RawScalar::Float32 }, { "DOUBLE", RawScalar::Float64 },
    { "FLOAT64", RawScalar::Float64 } };
  for (const auto& n : names)
  {
    if (upper == n.first)
    {
      t = n.second;
      return true;
    }
  }
  return false;
}

// "FLOAT32", "Vec2FLOAT32" (Inviwo's vectors), "UCHAR".
std::string ParseFormat(const std::string& value, RawVolumeLayout* layout)
{
  std::string upper = Upper(value);
  int components = 1;
  if (upper.size() > 4 && upper.compare(0, 3, "VEC") == 0 && upper[3] >= '2' && upper[3] <= '4')
  {
    components = upper[3] - '0';
    upper = upper.substr(4);
  }
  if (!ScalarFromName(upper, layout->Type))
  {
    return "Format '" + value +
      "' is not a scalar format this reader knows (UCHAR, CHAR, USHORT, SHORT, UINT, INT, FLOAT, DOUBLE, the "
      "Inviwo names UINT8 ... FLOAT64, or Vec2..Vec4 of those)";
  }
  layout->Components = components;
  return std::string();
}

std::string ReadTriple(std::istringstream& in, double v[3], const char* what)
{
  for (int k = 0; k < 3; ++k)
  {
    std::string t;
    if (!(in >> t) || !ParseDouble(t, v[k]) || !std::isfinite(v[k]))
    {
      return std::string(what) + " needs three finite numbers";
    }
  }
  return std::string();
}

std::string JoinPath(const std::string& folder, const std::string& name)
{
  if (name.empty() || name[0] == '/' || folder.empty())
  {
    return name;
  }
  return folder + "/" + name;
}

// The values of one descriptor, before they are checked against each other.
struct DescriptorFields
{
  std::string DataFile;
  bool HaveResolution = false, HaveFormat = false, HaveSpacing = false, HaveOffset = false;
  bool HaveBasis[3] = { false, false, false };
  double Basis[3][3] = {};
  double Offset[3] = {};
};

std::string ReadDescriptorLine(const std::string& key, std::istringstream& rest, const std::string& value,
  DescriptorFields& f, RawVolumeLayout* layout)
{
  if (key == "OBJECTFILENAME" || key == "RAWFILE")
  {
    f.DataFile = value;
    return value.empty() ? key + " names no file" : std::string();
  }
  if (key == "RESOLUTION" || key == "DIMENSIONS")
  {
    f.HaveResolution = true;
    return ReadDims(rest, layout->Dims, "Resolution");
  }
  if (key == "FORMAT")
  {
    f.HaveFormat = true;
    return ParseFormat(value, layout);
  }
  if (key == "SLICETHICKNESS" || key == "SPACING")
  {
    f.HaveSpacing = true;
    return ReadTriple(rest, layout->Spacing, "SliceThickness");
  }
  if (key == "BYTEORDER")
  {
    const std::string v = Upper(value);
    if (v != "LITTLEENDIAN" && v != "BIGENDIAN")
    {
      return "ByteOrder '" + value + "' is neither LittleEndian nor BigEndian";
    }
    layout->LittleEndian = v == "LITTLEENDIAN";
    return std::string();
  }
  if (key == "OBJECTMODEL")
  {
    const std::string v = Upper(value);
    if (v == "RGB" || v == "RGBA")
    {
      layout->Components = static_cast<int>(v.size());
    }
    else if (v != "I")
    {
      return "ObjectModel '" + value + "' is not I, RGB or RGBA";
    }
    return std::string();
  }
  if (key == "OFFSET")
  {
    f.HaveOffset = true;
    return ReadTriple(rest, f.Offset, "Offset");
  }
  for (int b = 0; b < 3; ++b)
  {
    if (key == "BASISVECTOR" + std::string(1, static_cast<char>('1' + b)))
    {
      f.HaveBasis[b] = true;
      return ReadTriple(rest, f.Basis[b], key.c_str());
    }
  }
  return std::string(); // DataRange, ValueRange, Modality, Unit...: not needed for the voxels
}

// Inviwo's basis spans the volume from edge to edge: voxel centres lie
// basis/n apart, the first half a voxel in from Offset. Only an axis-aligned
// basis is an image.
std::string ApplyBasis(const DescriptorFields& f, RawVolumeLayout* layout)
{
  if (!(f.HaveBasis[0] || f.HaveBasis[1] || f.HaveBasis[2]))
  {
    return std::string();
  }
  for (int b = 0; b < 3; ++b)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!f.HaveBasis[b] || (k != b && f.Basis[b][k] != 0) || (k == b && !(f.Basis[b][k] > 0)))
      {
        return "BasisVector1..3 must all be given and axis-aligned with positive lengths (a sheared or "
               "rotated volume is not an image)";
      }
    }
    layout->Spacing[b] = f.Basis[b][b] / static_cast<double>(layout->Dims[b]);
    layout->Origin[b] = (f.HaveOffset ? f.Offset[b] : 0.0) + 0.5 * layout->Spacing[b];
  }
  layout->SpacingGiven = true;
  return std::string();
}

void SwapToHost(unsigned char* p, std::uint64_t bytes, int width, bool little)
{
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  const bool hostLittle = first == 1;
  if (width == 1 || hostLittle == little)
  {
    return;
  }
  for (std::uint64_t i = 0; i + width <= bytes; i += width)
  {
    for (int a = 0, b = width - 1; a < b; ++a, --b)
    {
      std::swap(p[i + a], p[i + b]);
    }
  }
}

// A payload of `done` bytes (more when `longer`) where `bytes` were promised.
std::string WrongSize(const std::string& path, const char* verb, std::uint64_t done, std::uint64_t bytes, bool longer)
{
  TextStream msg;
  msg << path << " " << verb << " " << (longer ? "more than " : "") << done << " bytes, expected " << bytes
      << (longer ? " (not this volume's data)" : " (truncated)");
  return msg.str();
}

std::string ReadGzip(const std::string& path, unsigned char* out, std::uint64_t bytes)
{
  std::unique_ptr<std::remove_pointer<gzFile>::type, int (*)(gzFile)> gz(gzopen(path.c_str(), "rb"), gzclose);
  if (!gz)
  {
    return path + " cannot be opened";
  }
  // zlib reads a file without a gzip header as it is; a .gz must be gzip.
  if (gzdirect(gz.get()))
  {
    return path + " is named .gz but is not gzip-compressed";
  }
  std::uint64_t done = 0;
  while (done < bytes)
  {
    const unsigned chunk = static_cast<unsigned>(std::min<std::uint64_t>(bytes - done, 1u << 30));
    const int n = gzread(gz.get(), out + done, chunk);
    if (n < 0)
    {
      int code = 0;
      return path + ": the gzip stream is damaged (" + gzerror(gz.get(), &code) + ")";
    }
    if (n == 0)
    {
      break;
    }
    done += static_cast<std::uint64_t>(n);
  }
  unsigned char extra;
  const bool longer = done == bytes && gzread(gz.get(), &extra, 1) > 0;
  return done != bytes || longer ? WrongSize(path, "unpacks to", done, bytes, longer) : std::string();
}

std::string ReadPlain(const std::string& path, unsigned char* out, std::uint64_t bytes)
{
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file)
  {
    return path + " cannot be opened";
  }
  std::uint64_t done = 0;
  while (done < bytes)
  {
    const size_t n = std::fread(out + done, 1, static_cast<size_t>(std::min<std::uint64_t>(bytes - done, 1u << 30)),
      file.get());
    if (n == 0)
    {
      break;
    }
    done += n;
  }
  const bool longer = done == bytes && std::fgetc(file.get()) != EOF;
  return done != bytes || longer ? WrongSize(path, "holds", done, bytes, longer) : std::string();
}

} // namespace

std::string ParseVolumeDescriptor(const std::string& text, const std::string& folder, RawVolumeLayout* layout)
{
  *layout = RawVolumeLayout();
  DescriptorFields f;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line))
  {
    ++number;
    const size_t hash = line.find('#');
    line = Trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (line.empty())
    {
      continue;
    }
    const size_t colon = line.find(':');
    if (colon == std::string::npos)
    {
      return "line " + std::to_string(number) + " ('" + line.substr(0, 40) + "') has no 'Key: value'";
    }
    const std::string key = Upper(Trim(line.substr(0, colon)));
    const std::string value = Trim(line.substr(colon + 1));
    std::istringstream rest(value);
    const std::string err = ReadDescriptorLine(key, rest, value, f, layout);
    if (!err.empty())
    {
      return "line " + std::to_string(number) + ": " + err;
    }
  }
  if (f.DataFile.empty() || !f.HaveResolution || !f.HaveFormat)
  {
    return "a volume descriptor needs ObjectFileName (or RawFile), Resolution and Format";
  }
  layout->DataFile = JoinPath(folder, f.DataFile);
  layout->Gzip = EndsWith(Lower(f.DataFile), ".gz");
  layout->SpacingGiven = f.HaveSpacing;
  if (f.HaveSpacing && !(layout->Spacing[0] > 0 && layout->Spacing[1] > 0 && layout->Spacing[2] > 0))
  {
    return "SliceThickness must be positive";
  }
  return ApplyBasis(f, layout);
}

std::string ParseRawFileName(const std::string& path, RawVolumeLayout* layout)
{
  *layout = RawVolumeLayout();
  const size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.size() > 255)
  {
    return "the file name is longer than 255 bytes";
  }
  static const std::regex pattern("_([0-9]{1,18})x([0-9]{1,18})x([0-9]{1,18})_(u?int(8|16|32)|float(32|64)?|double)"
                                  "(le|be)?\\.raw(\\.gz)?$",
    std::regex::icase);
  std::smatch m;
  if (!std::regex_search(name, m, pattern))
  {
    return "the file name '" + name +
      "' does not say the volume's layout: a raw volume is named <name>_<W>x<H>x<D>_<type>[le|be].raw[.gz], "
      "type uint8, int8, uint16, int16, uint32, int32, float32 or float64 (or open its .dat descriptor)";
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!PositiveInt(m[k + 1].str(), layout->Dims[k]))
    {
      return "the file name's size '" + m[k + 1].str() + "' is not a positive integer";
    }
  }
  std::string type = Upper(m[4].str());
  if (type == "FLOAT")
  {
    type = "FLOAT32";
  }
  ScalarFromName(type, layout->Type);
  layout->LittleEndian = Lower(m[7].str()) != "be";
  layout->DataFile = path;
  layout->Gzip = m[8].matched;
  return std::string();
}

std::string DescribeRawVolume(const std::string& path, std::uint64_t memoryLimit, RawVolumeLayout* layout)
{
  std::uint64_t size = 0;
  if (!FileSize(path, size))
  {
    return path + " does not exist or is not a regular file";
  }
  std::string err;
  if (EndsWith(Lower(path), ".dat"))
  {
    const size_t slash = path.find_last_of('/');
    err = size > (1u << 20) ? "the descriptor is over 1 MiB: not a volume descriptor"
                            : ParseVolumeDescriptor(Head(path, 1u << 20),
                                slash == std::string::npos ? std::string() : path.substr(0, slash), layout);
    if (err.empty() && !FileSize(layout->DataFile, size))
    {
      err = "the payload " + layout->DataFile + " it names does not exist or is not a regular file";
    }
  }
  else
  {
    err = ParseRawFileName(path, layout);
  }
  if (!err.empty())
  {
    return path + ": " + err;
  }
  VolumeHeader h;
  for (int k = 0; k < 3; ++k)
  {
    h.Dims[k] = layout->Dims[k];
  }
  h.ScalarBytes = RawScalarBytes(layout->Type);
  h.Components = layout->Components;
  h.Compressed = layout->Gzip;
  err = CheckPayload(h, size, memoryLimit ? memoryLimit : DefaultMemoryLimit(), true);
  return err.empty() ? err : layout->DataFile + ": " + err;
}

std::string ReadRawVolume(const RawVolumeLayout& layout, void* out, std::uint64_t outBytes)
{
  std::uint64_t bytes = static_cast<std::uint64_t>(RawScalarBytes(layout.Type)) * layout.Components;
  for (long long d : layout.Dims)
  {
    if (d <= 0 || !Mul(bytes, static_cast<std::uint64_t>(d), bytes))
    {
      return layout.DataFile + ": the layout's size overflows";
    }
  }
  if (bytes != outBytes)
  {
    return layout.DataFile + ": the output buffer does not hold the volume";
  }
  unsigned char* p = static_cast<unsigned char*>(out);
  const std::string err = layout.Gzip ? ReadGzip(layout.DataFile, p, bytes) : ReadPlain(layout.DataFile, p, bytes);
  if (err.empty())
  {
    SwapToHost(p, bytes, RawScalarBytes(layout.Type), layout.LittleEndian);
  }
  return err;
}

} // namespace pdvr

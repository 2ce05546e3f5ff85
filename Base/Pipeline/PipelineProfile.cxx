#include "PipelineProfile.h"

#include "NumberText.h"

#include <climits>
#include <cstring>
#include <sstream>
#include <vector>

namespace pdvr
{
namespace pipeline
{
namespace
{
const char* const StorageNames[] = { "exact", "native", "unorm8", "snorm8", "unorm16", "snorm16", "fp32",
  "fp16" };
const char* const FilterNames[] = { "exact", "float-fused", "unorm8-integer", "native" };

template <class E, size_t N>
bool ByName(const char* const (&names)[N], const std::string& name, E* out)
{
  for (size_t i = 0; i < N; ++i)
  {
    if (name == names[i])
    {
      *out = static_cast<E>(i);
      return true;
    }
  }
  return false;
}

template <size_t N>
std::string Join(const char* const (&names)[N])
{
  std::string s;
  for (size_t i = 0; i < N; ++i)
  {
    s += (i ? ", " : "") + std::string(names[i]);
  }
  return s;
}

// A whole decimal int (Base/Text's parser; no leading '+', as before).
bool ParseInt(const std::string& text, int* v)
{
  long long x = 0;
  if (text.empty() || text[0] == '+' || !ParseInteger(text, x) || x < INT_MIN || x > INT_MAX)
  {
    return false;
  }
  *v = static_cast<int>(x);
  return true;
}

// "8" or "float" (0): the bits of an output or compositing stage.
bool ParseBits(const std::string& text, int* bits)
{
  if (text == "float")
  {
    *bits = 0;
    return true;
  }
  return ParseInt(text, bits) && *bits == 8;
}

// "P:EMIN:EMAX" or "P:EMIN:EMAX:sub": a custom format (MPFR's exponent
// convention), valid by docs/numerics.md's rules.
bool ParseCustomFormat(const std::string& text, NumberFormat* f)
{
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1)
  {
    parts.push_back(text.substr(start, colon - start));
  }
  parts.push_back(text.substr(start));
  if (parts.size() != 3 && !(parts.size() == 4 && parts[3] == "sub"))
  {
    return false;
  }
  NumberFormat out;
  long long v[3];
  for (int i = 0; i < 3; ++i)
  {
    if (!ParseInteger(parts[i], v[i]))
    {
      return false;
    }
  }
  if (v[0] < MinPrecision || v[0] > MaxPrecision || v[1] < -(1LL << 30) || v[2] > (1LL << 30))
  {
    return false;
  }
  out.Precision = static_cast<int>(v[0]);
  out.EMin = static_cast<long>(v[1]);
  out.EMax = static_cast<long>(v[2]);
  out.Subnormals = parts.size() == 4;
  if (!Validate(out).empty())
  {
    return false;
  }
  *f = out;
  return true;
}

bool Refuse(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

bool ApplyOne(const std::string& key, const std::string& value, PipelineProfile* p, std::string* error)
{
  if (key == "storage")
  {
    return VolumeStorageByName(value, &p->Storage) ||
      Refuse(error, "storage '" + value + "' is unknown (known: " + Join(StorageNames) + ")");
  }
  if (key == "filter")
  {
    return TextureFilterByName(value, &p->Filter) ||
      Refuse(error, "filter '" + value + "' is unknown (known: " + Join(FilterNames) + ")");
  }
  if (key == "table")
  {
    if (value == "exact")
    {
      p->TableWidth = -1;
      return true;
    }
    if (value == "auto")
    {
      p->TableWidth = 0;
      return true;
    }
    int w = 0;
    if (ParseInt(value, &w) && w >= 2 && w <= (1 << 20))
    {
      p->TableWidth = w;
      return true;
    }
    return Refuse(error, "table '" + value + "' must be auto, exact or a width of 2..1048576 entries");
  }
  if (key == "arithmetic")
  {
    return FormatByName(value, &p->RayLoop) || ParseCustomFormat(value, &p->RayLoop) ||
      Refuse(error, "arithmetic '" + value + "' is not a format (known: " + FormatNames() +
          ", or P:EMIN:EMAX[:sub] for p bits in that exponent range)");
  }
  if (key == "shading")
  {
    p->ExactShading = value == "exact";
    return value == "exact" || value == "native" || Refuse(error, "shading '" + value + "' must be native or exact");
  }
  if (key == "output")
  {
    return ParseBits(value, &p->OutputBits) || Refuse(error, "output '" + value + "' must be 8 or float");
  }
  if (key == "compositing")
  {
    return ParseBits(value, &p->CompositingBits) ||
      Refuse(error, "compositing '" + value + "' must be 8 or float");
  }
  if (key == "ranks")
  {
    return (ParseInt(value, &p->Ranks) && p->Ranks >= 1 && p->Ranks <= 1024) ||
      Refuse(error, "ranks '" + value + "' must be 1..1024");
  }
  if (key == "s")
  {
    double s = 0.0;
    return (ParseDouble(value, s) && s > 0.0 && s <= 1024.0 && (p->SamplesPerVoxel = s, true)) ||
      Refuse(error, "s '" + value + "' must be a number of samples per voxel in (0, 1024]");
  }
  return Refuse(error, "unknown profile stage '" + key +
      "' (known: storage, filter, table, arithmetic, shading, output, compositing, ranks, s)");
}
} // namespace

const char* VolumeStorageName(VolumeStorage s)
{
  return StorageNames[static_cast<int>(s)];
}

bool VolumeStorageByName(const std::string& name, VolumeStorage* s)
{
  return ByName(StorageNames, name, s);
}

const char* TextureFilterName(TextureFilter f)
{
  return FilterNames[static_cast<int>(f)];
}

bool TextureFilterByName(const std::string& name, TextureFilter* f)
{
  return ByName(FilterNames, name, f);
}

const char* SingleRendererProfileAt(int i)
{
  static const char* const names[] = { "vtk-gpu", "vtk-fixed-point" };
  return i >= 0 && i < 2 ? names[i] : nullptr;
}

std::string ProfileNames()
{
  return std::string(SingleRendererProfileAt(0)) + ", " + SingleRendererProfileAt(1) +
    ", paraview-icet-N (N ranks of vtk-gpu composited by IceT)";
}

bool ProfileByName(const std::string& name, PipelineProfile* profile, std::string* error)
{
  PipelineProfile p;
  FormatByName("fp32", &p.RayLoop);
  p.Name = name;
  if (name == "vtk-gpu")
  {
    *profile = p;
    return true;
  }
  if (name == "vtk-fixed-point")
  {
    p.Renderer = PipelineProfile::Family::VtkFixedPoint;
    *profile = p;
    return true;
  }
  const std::string prefix = "paraview-icet-";
  if (name.compare(0, prefix.size(), prefix) == 0)
  {
    int ranks = 0;
    if (ParseInt(name.substr(prefix.size()), &ranks) && ranks >= 1 && ranks <= 1024)
    {
      p.Ranks = ranks;
      *profile = p;
      return true;
    }
    return Refuse(error, "profile '" + name + "': N in paraview-icet-N must be a number of ranks, 1..1024");
  }
  return Refuse(error, "unknown renderer profile '" + name + "' (known: " + ProfileNames() + ")");
}

bool ApplyOverrides(const std::string& overrides, PipelineProfile* profile, std::string* error)
{
  PipelineProfile p = *profile;
  size_t start = 0;
  while (start < overrides.size())
  {
    size_t end = overrides.find(',', start);
    if (end == std::string::npos)
    {
      end = overrides.size();
    }
    const std::string item = overrides.substr(start, end - start);
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
    {
      return Refuse(error, "profile setting '" + item + "' must be key=value");
    }
    if (!ApplyOne(item.substr(0, eq), item.substr(eq + 1), &p, error))
    {
      return false;
    }
    start = end + 1;
  }
  *profile = p;
  return true;
}

std::string Describe(const PipelineProfile& p)
{
  std::string table = p.TableWidth < 0 ? "exact" : p.TableWidth == 0 ? "auto" : FormatDouble(p.TableWidth);
  return "renderer=" + std::string(p.Renderer == PipelineProfile::Family::VtkGpu ? "vtk-gpu" : "vtk-fixed-point") +
    ",storage=" + VolumeStorageName(p.Storage) + ",filter=" + TextureFilterName(p.Filter) + ",table=" + table +
    ",arithmetic=" + FormatName(p.RayLoop) + ",output=" + (p.OutputBits ? FormatDouble(p.OutputBits) : "float") +
    ",ranks=" + FormatDouble(p.Ranks) + ",compositing=" + (p.CompositingBits ? FormatDouble(p.CompositingBits) : "float") +
    ",s=" + FormatDouble(p.SamplesPerVoxel) + ",shading=" + (p.ExactShading ? "exact" : "native");
}

} // namespace pipeline
} // namespace pdvr

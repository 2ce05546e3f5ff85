#include "PrecisionIceT.h"
#include "PrecisionRealRenderers.h"

#include "ImageOutput.h"
#include "NumberText.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPipelineProfileRenderer.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataWriter.h"
#include <vtksys/Process.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include <unistd.h>

namespace pdvr
{
namespace audit
{

using json::Value;

bool SplitExtent(const Extent& whole, int pieces, std::vector<Extent>* out, std::string* error)
{
  out->clear();
  if (pieces < 1)
  {
    *error = "the number of ranks must be a whole number >= 1 (got " + std::to_string(pieces) + ")";
    return false;
  }
  auto text = [](const Extent& e) {
    TextStream s;
    s << "[" << e[0] << ", " << e[1] << ", " << e[2] << ", " << e[3] << ", " << e[4] << ", " << e[5] << "]";
    return s.str();
  };
  for (int piece = 0; piece < pieces; ++piece)
  {
    Extent ext = whole;
    int num = pieces, p = piece;
    while (num > 1)
    {
      const int size[3] = { ext[1] - ext[0], ext[3] - ext[2], ext[5] - ext[4] };
      int axis = -1;
      if (size[2] >= size[1] && size[2] >= size[0] && size[2] / 2 >= 1)
      {
        axis = 2;
      }
      else if (size[1] >= size[0] && size[1] / 2 >= 1)
      {
        axis = 1;
      }
      else if (size[0] / 2 >= 1)
      {
        axis = 0;
      }
      if (axis < 0)
      {
        if (p == 0)
        {
          num = 1;
          break;
        }
        *error = std::to_string(pieces) + " ranks: the extent " + text(whole) + " cannot be split into " +
          std::to_string(pieces) + " pieces (vtkExtentTranslator leaves piece " + std::to_string(piece) +
          " empty); use fewer ranks";
        return false;
      }
      const int first = num / 2;
      const int mid = size[axis] * first / num + ext[2 * axis];
      if (p < first)
      {
        ext[2 * axis + 1] = mid;
        num = first;
      }
      else
      {
        ext[2 * axis] = mid;
        num -= first;
        p -= first;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (ext[2 * k + 1] <= ext[2 * k] && whole[2 * k + 1] > whole[2 * k])
      {
        *error = std::to_string(pieces) + " ranks: the extent " + text(whole) + " cannot be split into " +
          std::to_string(pieces) + " pieces of at least one cell (vtkExtentTranslator makes piece " +
          std::to_string(piece) + " flat: " + text(ext) + "); use fewer ranks";
        return false;
      }
    }
    out->push_back(ext);
  }
  return true;
}

namespace
{
// The pieces of the image's whole extent for `ranks` ranks (SplitExtent).
bool SplitImage(vtkImageData* image, int ranks, std::vector<Extent>* out, std::string* error)
{
  int whole[6];
  image->GetExtent(whole);
  return SplitExtent({ whole[0], whole[1], whole[2], whole[3], whole[4], whole[5] }, ranks, out, error);
}
} // namespace

double StillSampleDistance(const double spacing[3], const Extent& extent)
{
  double dist = (spacing[0] + spacing[1] + spacing[2]) / 6.0;
  const double cells = static_cast<double>(extent[1] - extent[0]) * (extent[3] - extent[2]) * (extent[5] - extent[4]);
  const double avg = std::pow(cells, 0.333);
  if (avg < 100)
  {
    dist *= 0.01 + (1 - 0.01) * avg / 100;
  }
  const float d = static_cast<float>(dist);
  const float sample = static_cast<float>((spacing[0] + spacing[1] + spacing[2]) / 6.0);
  const float ratio = sample / d;
  return (ratio < 0.999f || ratio > 1.001f) ? d : sample;
}

namespace
{
// vtkBlockSortHelper::BackToFront::CompareBoundsOrderWithUncertainty (VTK
// 9.2, perspective camera at eye): 1 if box b is in front of box a, -1 if
// behind, 0 if they share no face (no order needed or known).
int CompareWithUncertainty(const std::array<double, 6>& a, const std::array<double, 6>& b, const double eye[3])
{
  double ap[6], bp[6];
  for (int i = 0; i < 6; ++i)
  {
    const int low = 2 * (i / 2);
    bp[i] = std::min(std::max(b[i], a[low]), a[low + 1]);
    ap[i] = std::min(std::max(a[i], b[low]), b[low + 1]);
  }
  int dims = 0;
  std::vector<int> degen, size;
  for (int i = 0; i < 6; i += 2)
  {
    if (ap[i] != ap[i + 1])
    {
      size.push_back(static_cast<int>(ap[i + 1] - ap[i])); // VTK keeps these in an int
      ++dims;
    }
    else
    {
      degen.push_back(i / 2);
    }
  }
  if (dims == 3)
  {
    degen = { size[0] < size[1] ? (size[0] < size[2] ? 0 : 2) : (size[1] < size[2] ? 1 : 2) };
    dims = 2;
  }
  double atob[3] = { b[0] + b[1] - a[0] - a[1], b[2] + b[3] - a[2] - a[3], b[4] + b[5] - a[4] - a[5] };
  const double length = std::sqrt(atob[0] * atob[0] + atob[1] * atob[1] + atob[2] * atob[2]);
  if (length != 0.0)
  {
    for (double& x : atob)
    {
      x /= length;
    }
  }
  const int axis = degen[0];
  if (std::fabs(ap[2 * axis] - bp[2 * axis]) > 0.01 * length)
  {
    return 0;
  }
  double point[3], direction[3];
  for (int k = 0; k < 3; ++k)
  {
    point[k] = 0.25 * (ap[2 * k] + ap[2 * k + 1] + bp[2 * k] + bp[2 * k + 1]);
    direction[k] = point[k] - eye[k];
  }
  if (dims == 2)
  {
    const double dot = direction[axis]; // only the sign counts
    if (dot == 0)
    {
      return 0;
    }
    return dot * atob[axis] < 0 ? 1 : -1;
  }
  return 0;
}
} // namespace

std::vector<int> FrontToBack(const std::vector<std::array<double, 6>>& bounds, const double eye[3])
{
  // VTK's sort takes, in rank order, the first box that no face neighbour
  // is in front of, again and again. Boxes sharing only an edge get no
  // order; which comes first still decides how radix-kr pairs the images.
  std::vector<int> working, result;
  for (int i = 0; i < static_cast<int>(bounds.size()); ++i)
  {
    working.push_back(i);
  }
  while (!working.empty())
  {
    bool found = false;
    for (size_t w = 0; w < working.size(); ++w)
    {
      const int i = working[w];
      bool behind = false;
      for (int j : working)
      {
        if (j != i && CompareWithUncertainty(bounds[static_cast<size_t>(i)], bounds[static_cast<size_t>(j)], eye) > 0)
        {
          behind = true;
          break;
        }
      }
      if (!behind)
      {
        result.push_back(i);
        working.erase(working.begin() + static_cast<std::ptrdiff_t>(w));
        found = true;
        break;
      }
    }
    if (!found)
    {
      // VTK warns "sorting failed" and drops the rest; kept in rank order.
      result.insert(result.end(), working.begin(), working.end());
      break;
    }
  }
  return result;
}

namespace
{
Value IntList(const Extent& e)
{
  Value v = Value::MakeArray();
  for (int x : e)
  {
    v.Append(Value::MakeNumber(x));
  }
  return v;
}

Value NumberList(const double* x, int n)
{
  Value v = Value::MakeArray();
  for (int i = 0; i < n; ++i)
  {
    v.Append(Value::MakeNumber(x[i]));
  }
  return v;
}

std::array<double, 6> PieceBounds(vtkImageData* image, const Extent& ext)
{
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  std::array<double, 6> b{};
  for (int k = 0; k < 3; ++k)
  {
    const double lo = o[k] + ext[2 * k] * s[k], hi = o[k] + ext[2 * k + 1] * s[k];
    b[2 * k] = std::min(lo, hi);
    b[2 * k + 1] = std::max(lo, hi);
  }
  return b;
}

// The points of extent ext only (the piece a rank gets: its own scalars,
// so its own range).
vtkSmartPointer<vtkImageData> PieceImage(vtkImageData* image, const Extent& ext)
{
  int whole[6], dims[3];
  image->GetExtent(whole);
  image->GetDimensions(dims);
  vtkDataArray* src = image->GetPointData()->GetScalars();
  auto piece = vtkSmartPointer<vtkImageData>::New();
  piece->SetOrigin(image->GetOrigin());
  piece->SetSpacing(image->GetSpacing());
  piece->SetDirectionMatrix(image->GetDirectionMatrix());
  piece->SetExtent(ext[0], ext[1], ext[2], ext[3], ext[4], ext[5]);
  vtkSmartPointer<vtkDataArray> values;
  values.TakeReference(src->NewInstance());
  values->SetNumberOfComponents(1);
  values->SetNumberOfTuples(
    static_cast<vtkIdType>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) * (ext[5] - ext[4] + 1));
  vtkIdType dst = 0;
  for (int k = ext[4]; k <= ext[5]; ++k)
  {
    for (int j = ext[2]; j <= ext[3]; ++j)
    {
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        const vtkIdType at = (i - whole[0]) +
          static_cast<vtkIdType>(dims[0]) * ((j - whole[2]) + static_cast<vtkIdType>(dims[1]) * (k - whole[4]));
        values->SetTuple(dst++, at, src);
      }
    }
  }
  values->SetName(src->GetName() ? src->GetName() : "scalars");
  piece->GetPointData()->SetScalars(values);
  return piece;
}

bool ParseIceTSettings(const std::string& settings, std::string* keep, std::string* compositing,
  std::string* grouping, std::string* error)
{
  *compositing = "ubyte";
  *grouping = "radix-kr";
  keep->clear();
  std::istringstream items(settings);
  std::string item;
  while (std::getline(items, item, ','))
  {
    const size_t a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
    if (a == std::string::npos)
    {
      continue;
    }
    item = item.substr(a, b - a + 1);
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "compositing")
    {
      if (value != "float" && value != "ubyte")
      {
        *error = "compositing=" + value + ": known are ubyte (IceT's RGBA_UBYTE) and float";
        return false;
      }
      *compositing = value;
    }
    else if (key == "grouping")
    {
      if (value != "radix-kr" && value != "sequential")
      {
        *error = "grouping=" + value + ": known are radix-kr and sequential";
        return false;
      }
      *grouping = value;
    }
    else if (key != "ranks") // implied by the number of ranks
    {
      *keep += (keep->empty() ? "" : ",") + item;
    }
  }
  return true;
}

std::uint8_t ToByte(double v)
{
  // numpy's round(clip(v, 0, 1) * 255): ties to even.
  return static_cast<std::uint8_t>(std::nearbyint(std::min(1.0, std::max(0.0, v)) * 255.0));
}
} // namespace

bool SimulateIceT(const IceTScene& scene, int ranks, const std::string& settings, double s,
  const std::vector<float>& jitter, RgbaImage* out, Value* record, std::string* error)
{
  const auto t0 = std::chrono::steady_clock::now();
  std::string profileSettings, compositing, grouping;
  if (!ParseIceTSettings(settings, &profileSettings, &compositing, &grouping, error))
  {
    return false;
  }
  std::vector<Extent> extents;
  if (!SplitImage(scene.Image, ranks, &extents, error))
  {
    return false;
  }
  const double* spacing = scene.Image->GetSpacing();
  std::vector<RgbaImage> images;
  std::vector<std::array<double, 6>> bounds;
  Value pieces = Value::MakeArray();
  int opacityTable = 0, colourTable = 0;
  std::string description;
  for (int rank = 0; rank < ranks; ++rank)
  {
    const Extent& ext = extents[static_cast<size_t>(rank)];
    vtkSmartPointer<vtkImageData> piece = PieceImage(scene.Image, ext);
    const double d = s > 0
      ? std::min(std::fabs(spacing[0]), std::min(std::fabs(spacing[1]), std::fabs(spacing[2]))) / s
      : StillSampleDistance(spacing, ext);
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacity(scene.Opacity);
    property->SetColor(scene.Colour);
    property->SetInterpolationTypeToLinear();
    property->SetScalarOpacityUnitDistance(scene.UnitDistance);
    vtkNew<vtkPipelineProfileRenderer> r;
    r->SetProfile("vtk-gpu");
    r->SetProfileSettings(profileSettings.c_str());
    r->SetSampleDistance(d);
    r->SetJitterTable(JitterArray(jitter));
    r->SetWindowOffset(0, 0);
    if (!r->ComputeImage(piece, property, scene.Camera, scene.Size[0], scene.Size[1]))
    {
      *error = "simulation of rank " + std::to_string(rank) + " of " + std::to_string(ranks) + " (" +
        (profileSettings.empty() ? std::string("as is") : profileSettings) + "): " + r->GetLastError();
      return false;
    }
    images.push_back(FromVtk(r->GetOutputImage()));
    bounds.push_back(PieceBounds(scene.Image, ext));
    double range[2];
    piece->GetPointData()->GetScalars()->GetRange(range, 0);
    Value p = Value::MakeObject();
    p.Set("rank", Value::MakeNumber(rank));
    p.Set("extent", IntList(ext));
    p.Set("bounds", NumberList(bounds.back().data(), 6));
    p.Set("sample_distance", Value::MakeNumber(r->GetLastSampleDistance()));
    p.Set("scalar_range", NumberList(range, 2));
    p.Set("opacity_table", Value::MakeNumber(r->GetLastOpacityTableWidth()));
    p.Set("colour_table", Value::MakeNumber(r->GetLastColourTableWidth()));
    p.Set("description", Value::MakeString(r->GetLastDescription()));
    pieces.Append(p);
    opacityTable = std::max(opacityTable, r->GetLastOpacityTableWidth());
    colourTable = std::max(colourTable, r->GetLastColourTableWidth());
    if (rank == 0)
    {
      description = r->GetLastDescription();
    }
  }
  double eye[3];
  scene.Camera->GetPosition(eye);
  const std::vector<int> order = FrontToBack(bounds, eye);
  out->Width = scene.Size[0];
  out->Height = scene.Size[1];
  out->Rgba.assign(static_cast<size_t>(4) * out->Width * out->Height, 0.0);
  std::string composeError;
  if (compositing == "float")
  {
    std::vector<std::vector<float>> ordered;
    for (int i : order)
    {
      const std::vector<double>& src = images[static_cast<size_t>(i)].Rgba;
      ordered.emplace_back(src.begin(), src.end());
    }
    std::vector<float> blended;
    if (grouping == "sequential")
    {
      blended = ordered.back();
      for (size_t r = ordered.size() - 1; r-- > 0;)
      {
        blended = pipeline::CompositeRadixKrFloat({ ordered[r], blended }, &composeError);
      }
    }
    else
    {
      blended = pipeline::CompositeRadixKrFloat(ordered, &composeError);
    }
    std::copy(blended.begin(), blended.end(), out->Rgba.begin());
  }
  else
  {
    std::vector<std::vector<std::uint8_t>> ordered;
    for (int i : order)
    {
      const std::vector<double>& src = images[static_cast<size_t>(i)].Rgba;
      std::vector<std::uint8_t> bytes(src.size());
      std::transform(src.begin(), src.end(), bytes.begin(), ToByte);
      ordered.push_back(std::move(bytes));
    }
    const std::vector<std::uint8_t> blended = grouping == "sequential"
      ? pipeline::CompositeFrontToBack(ordered)
      : pipeline::CompositeRadixKr(ordered, &composeError);
    for (size_t k = 0; k < blended.size() && k < out->Rgba.size(); ++k)
    {
      out->Rgba[k] = blended[k] / 255.0;
    }
  }
  if (!composeError.empty())
  {
    *error = composeError;
    return false;
  }
  Value orderList = Value::MakeArray();
  for (int i : order)
  {
    orderList.Append(Value::MakeNumber(i));
  }
  *record = Value::MakeObject();
  record->Set("profile", Value::MakeString("paraview-icet-" + std::to_string(ranks)));
  record->Set("ranks", Value::MakeNumber(ranks));
  record->Set("settings", Value::MakeString(settings));
  record->Set("compositing", Value::MakeString(compositing));
  record->Set("grouping", ranks > 1 ? Value::MakeString(grouping) : Value());
  record->Set("order_front_to_back", orderList);
  record->Set("pieces", pieces);
  record->Set("s", s > 0 ? Value::MakeNumber(s) : Value());
  record->Set("description", Value::MakeString(description));
  record->Set("opacity_table", Value::MakeNumber(opacityTable));
  record->Set("colour_table", Value::MakeNumber(colourTable));
  record->Set("seconds",
    Value::MakeNumber(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  return true;
}

namespace
{
// The end of the ranks' output without stack-frame lines; VTK's error
// lines and Python tracebacks first if any.
std::string Tail(const std::string& text, size_t lines = 12)
{
  static const std::regex frame("^\\s*\\d+\\s+0x[0-9a-f]");
  std::vector<std::string> kept, errors;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.find_first_not_of(" \t\r") == std::string::npos || std::regex_search(line, frame))
    {
      continue;
    }
    kept.push_back(line);
    if (line.find("ERR|") != std::string::npos || line.find("Error") != std::string::npos ||
      line.find("Traceback") != std::string::npos)
    {
      errors.push_back(line);
    }
  }
  const size_t first = kept.size() > lines ? kept.size() - lines : 0;
  std::vector<std::string> tail(kept.begin() + static_cast<std::ptrdiff_t>(first), kept.end());
  std::string out;
  for (size_t i = 0; i < errors.size() && i < 6; ++i)
  {
    if (std::find(tail.begin(), tail.end(), errors[i]) == tail.end())
    {
      out += errors[i] + "\n";
    }
  }
  for (size_t i = 0; i < tail.size(); ++i)
  {
    out += tail[i] + (i + 1 < tail.size() ? "\n" : "");
  }
  return out;
}

int FailedRank(const std::string& text)
{
  std::smatch m;
  for (const char* pattern : { "rank (\\d+) of \\d+ failed", "process rank (\\d+)", "\\[pvbatch\\.(\\d+)\\s*\\][^\\n]*ERR\\|" })
  {
    if (std::regex_search(text, m, std::regex(pattern)))
    {
      return std::atoi(m[1].str().c_str());
    }
  }
  return -1;
}

// The scene as the ranks' script reads it (scene.json): the transfer
// functions' nodes, the camera and size. ParaView's RGBPoints and opacity
// Points carry no midpoint or sharpness, so a function with others is refused.
bool SceneJson(const IceTScene& scene, const std::string& array, Value* out, std::string* error)
{
  // Nodes (x, y, midpoint, sharpness) of the opacity and (x, r, g, b,
  // midpoint, sharpness) of the colour function.
  auto nodes = [error](int count, int width, const std::function<void(int, double*)>& node, Value* list) {
    for (int i = 0; i < count; ++i)
    {
      double v[6];
      node(i, v);
      if (v[width - 2] != 0.5 || v[width - 1] != 0.0)
      {
        *error = "ParaView's RGBPoints and opacity Points carry no node midpoint/sharpness other than 0.5/0: "
                 "this transfer function cannot be given to ParaView";
        return false;
      }
      list->Append(NumberList(v, width));
    }
    return true;
  };
  Value opacity = Value::MakeArray(), colour = Value::MakeArray();
  if (!nodes(scene.Opacity->GetSize(), 4, [&scene](int i, double* v) { scene.Opacity->GetNodeValue(i, v); },
        &opacity) ||
    !nodes(scene.Colour->GetSize(), 6, [&scene](int i, double* v) { scene.Colour->GetNodeValue(i, v); }, &colour))
  {
    return false;
  }
  if (scene.Colour->GetColorSpace() != VTK_CTF_RGB)
  {
    *error = "the colour function is not in RGB colour space; ParaView is set to RGB here";
    return false;
  }
  Value camera = Value::MakeObject();
  camera.Set("position", NumberList(scene.Camera->GetPosition(), 3));
  camera.Set("focal_point", NumberList(scene.Camera->GetFocalPoint(), 3));
  camera.Set("view_up", NumberList(scene.Camera->GetViewUp(), 3));
  camera.Set("view_angle", Value::MakeNumber(scene.Camera->GetViewAngle()));
  *out = Value::MakeObject();
  out->Set("array", Value::MakeString(array));
  out->Set("opacity", opacity);
  out->Set("colour", colour);
  Value size = Value::MakeArray();
  size.Append(Value::MakeNumber(scene.Size[0])).Append(Value::MakeNumber(scene.Size[1]));
  out->Set("size", size);
  out->Set("unit_distance", Value::MakeNumber(scene.UnitDistance));
  out->Set("camera", camera);
  return true;
}

bool ReadJsonFile(const std::string& path, Value* value)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  return json::Parse(text.str(), *value).empty();
}

struct ProcessResult
{
  int ExitCode = -1;
  bool TimedOut = false;
  bool Started = false;
  std::string Output;
};

// Runs the command with its output (stdout and stderr) gathered.
ProcessResult Run(const std::vector<std::string>& command, double timeout)
{
  ProcessResult result;
  std::vector<const char*> argv;
  for (const std::string& a : command)
  {
    argv.push_back(a.c_str());
  }
  argv.push_back(nullptr);
  vtksysProcess* p = vtksysProcess_New();
  vtksysProcess_SetCommand(p, argv.data());
  vtksysProcess_SetTimeout(p, timeout);
  vtksysProcess_Execute(p);
  char* data = nullptr;
  int length = 0;
  int pipe;
  while ((pipe = vtksysProcess_WaitForData(p, &data, &length, nullptr)) != 0)
  {
    if (pipe == vtksysProcess_Pipe_STDOUT || pipe == vtksysProcess_Pipe_STDERR)
    {
      result.Output.append(data, static_cast<size_t>(length));
    }
  }
  vtksysProcess_WaitForExit(p, nullptr);
  const int state = vtksysProcess_GetState(p);
  result.Started = state != vtksysProcess_State_Error;
  result.TimedOut = state == vtksysProcess_State_Expired;
  if (state == vtksysProcess_State_Exited)
  {
    result.ExitCode = vtksysProcess_GetExitValue(p);
  }
  else if (state == vtksysProcess_State_Exception)
  {
    result.ExitCode = -vtksysProcess_GetExitException(p);
  }
  else if (state == vtksysProcess_State_Error)
  {
    result.Output += vtksysProcess_GetErrorString(p);
  }
  vtksysProcess_Delete(p);
  return result;
}
} // namespace

bool RenderRealIceT(const IceTScene& scene, int ranks, const IceTTools& tools, RgbaImage* out, Value* record,
  std::string* error)
{
  const auto t0 = std::chrono::steady_clock::now();
  if (ranks < 1)
  {
    *error = "the number of ranks must be a whole number >= 1 (got " + std::to_string(ranks) + ")";
    return false;
  }
  if (tools.Mpiexec.empty())
  {
    *error = "mpiexec is not on PATH: paraview-icet-N needs MPI (Debian: openmpi-bin)";
    return false;
  }
  if (tools.Pvbatch.empty())
  {
    *error = "pvbatch is not on PATH: paraview-icet-N needs ParaView's pvbatch (Debian: paraview)";
    return false;
  }
  if (tools.Script.empty() || !vtksys::SystemTools::FileExists(tools.Script, true))
  {
    *error = "the ranks' script (precisiondvr/icet_ranks.py) is not at '" + tools.Script + "'";
    return false;
  }
  std::vector<Extent> extents;
  if (!SplitImage(scene.Image, ranks, &extents, error))
  {
    return false;
  }
  // The volume with its scalars named, and scene.json, in a folder of this run.
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pdvr-icet-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data()))
  {
    *error = "cannot make a folder for the ranks in " + std::string(tmp && *tmp ? tmp : "/tmp");
    return false;
  }
  const std::string folder = name.data();
  struct Cleanup
  {
    std::string Folder;
    ~Cleanup() { vtksys::SystemTools::RemoveADirectory(this->Folder); }
  } cleanup{ folder };
  vtkNew<vtkImageData> image;
  image->ShallowCopy(scene.Image);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    *error = "the volume has no point scalars";
    return false;
  }
  const std::string array = scalars->GetName() && *scalars->GetName() ? scalars->GetName() : "scalars";
  if (!scalars->GetName() || !*scalars->GetName())
  {
    vtkSmartPointer<vtkDataArray> named;
    named.TakeReference(scalars->NewInstance());
    named->ShallowCopy(scalars);
    named->SetName(array.c_str());
    image->GetPointData()->SetScalars(named);
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName((folder + "/volume.vti").c_str());
  writer->SetInputData(image);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (!writer->Write())
  {
    *error = "could not write the volume to " + folder;
    return false;
  }
  Value sceneJson;
  if (!SceneJson(scene, array, &sceneJson, error))
  {
    return false;
  }
  if (!WriteText(json::Write(sceneJson, 0), folder + "/scene.json").empty())
  {
    *error = "could not write " + folder + "/scene.json";
    return false;
  }
  // OpenMPI's switches go to the ranks through env(1): this process's
  // environment is not changed (it may be a GUI with threads).
  std::vector<std::string> command{ "env" };
  if (!std::getenv("OMPI_MCA_rmaps_base_oversubscribe"))
  {
    command.push_back("OMPI_MCA_rmaps_base_oversubscribe=1");
  }
  if (geteuid() == 0)
  {
    for (const char* v : { "OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM" })
    {
      if (!std::getenv(v))
      {
        command.push_back(std::string(v) + "=1");
      }
    }
  }
  const size_t first = command.size();
  for (const std::string& a : { tools.Mpiexec, std::string("-np"), std::to_string(ranks), std::string("--oversubscribe"),
         tools.Pvbatch, std::string("--symmetric"), tools.Script, folder })
  {
    command.push_back(a);
  }
  const ProcessResult run = Run(command, tools.TimeoutSeconds);
  const std::string label = "mpiexec -np " + std::to_string(ranks) + " pvbatch";
  if (run.TimedOut)
  {
    *error = label + " did not finish in " + std::to_string(static_cast<int>(tools.TimeoutSeconds)) + " s";
    return false;
  }
  std::vector<Value> infos;
  for (int r = 0; r < ranks; ++r)
  {
    Value info;
    if (!ReadJsonFile(folder + "/rank-" + std::to_string(r) + ".json", &info))
    {
      const int bad = FailedRank(run.Output);
      *error = label + ": rank " + std::to_string(bad < 0 ? r : bad) + " failed (exit code " +
        std::to_string(run.ExitCode) + "); the output ends:\n" + Tail(run.Output);
      return false;
    }
    infos.push_back(info);
  }
  if (run.ExitCode != 0)
  {
    *error = label + " failed (exit code " + std::to_string(run.ExitCode) + "):\n" + Tail(run.Output);
    return false;
  }
  const Value* stable = infos[0].Find("stable");
  if (!stable || stable->T != Value::Bool || stable->N == 0.0)
  {
    *error = "pvbatch: the last two renders of the same scene differ (an unstable renderer)";
    return false;
  }
  // Rank 0's read-back: premultiplied RGBA8, rows from the bottom.
  std::ifstream raw(folder + "/image.rgba", std::ios::binary);
  std::vector<unsigned char> bytes(static_cast<size_t>(4) * scene.Size[0] * scene.Size[1]);
  if (!raw.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
  {
    *error = label + ": rank 0 wrote no image of " + std::to_string(scene.Size[0]) + " x " +
      std::to_string(scene.Size[1]);
    return false;
  }
  out->Width = scene.Size[0];
  out->Height = scene.Size[1];
  out->Rgba.resize(bytes.size());
  std::transform(bytes.begin(), bytes.end(), out->Rgba.begin(), [](unsigned char b) { return b / 255.0; });
  // The record: what each rank rendered, and VTK's still-render distance for
  // its extent (not readable from ParaView's mapper).
  const double* spacing = scene.Image->GetSpacing();
  Value pieces = Value::MakeArray(), expected = Value::MakeArray();
  bool asExpected = true;
  for (int r = 0; r < ranks; ++r)
  {
    const Value& info = infos[static_cast<size_t>(r)];
    Value p = Value::MakeObject();
    p.Set("rank", Value::MakeNumber(r));
    const Value* ext = info.Find("extent");
    Extent e{};
    const bool hasExtent = ext && ext->T == Value::Array && ext->A.size() == 6;
    for (size_t k = 0; hasExtent && k < 6; ++k)
    {
      e[k] = static_cast<int>(ext->A[k].N);
    }
    p.Set("extent", hasExtent ? *ext : Value());
    p.Set("bounds", info.Find("bounds") ? *info.Find("bounds") : Value());
    p.Set("scalar_range", info.Find("scalar_range") ? *info.Find("scalar_range") : Value());
    p.Set("sample_distance", hasExtent ? Value::MakeNumber(StillSampleDistance(spacing, e)) : Value());
    pieces.Append(p);
    expected.Append(IntList(extents[static_cast<size_t>(r)]));
    asExpected = asExpected && hasExtent && e == extents[static_cast<size_t>(r)];
  }
  auto text = [&infos](const char* key) {
    const Value* v = infos[0].Find(key);
    return v && v->T == Value::String ? v->S : std::string("unknown");
  };
  std::string shown;
  for (size_t i = first; i < first + 4; ++i)
  {
    shown += command[i] + " ";
  }
  *record = Value::MakeObject();
  record->Set("renderer", Value::MakeString("paraview-icet-" + std::to_string(ranks)));
  record->Set("ranks", Value::MakeNumber(ranks));
  record->Set("opengl_renderer", Value::MakeString(text("OpenGL renderer string")));
  record->Set("opengl_version", Value::MakeString(text("OpenGL version string")));
  record->Set("first_frame_differs", infos[0].Find("first_frame_differs") ? *infos[0].Find("first_frame_differs") : Value());
  record->Set("pieces", pieces);
  record->Set("expected_extents", expected);
  record->Set("extents_as_expected", Value::MakeBool(asExpected));
  record->Set("jitter", Value::MakeBool(true));
  record->Set("seconds",
    Value::MakeNumber(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  record->Set("command", Value::MakeString(shown + "pvbatch --symmetric <script> <folder>"));
  return true;
}

} // namespace audit
} // namespace pdvr

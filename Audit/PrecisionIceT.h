// paraview-icet-N: N ranks of VTK's GPU ray caster in ParaView's stock
// "Volume" representation, composited by IceT (docs/audit.md).
//
// What a rank of ParaView 5.11 does (from VTK 9.2's and ParaView 5.11's
// source): its piece is the extent translator's block (pieces share a plane
// of points); the GPU mapper's still-render sample distance is
// vtkVolumeMapper::SpacingAdjustedSampleDistance of the piece's own extent;
// the volume texture's scalar range, and so the tables' range and width,
// are the piece's own; jitter is VTK's blue noise indexed by window pixel;
// the piece's premultiplied RGBA8 framebuffer goes to IceT, which blends the
// ranks in visibility order with its truncating byte "over", pairing
// partial images in radix-kr's binary tree.
//
// The real image is ParaView itself: `mpiexec -np N pvbatch --symmetric`
// on the ranks' script (precisiondvr/icet_ranks.py, a file of the Python
// package), rank 0 reading back IceT's composited image. The simulation is
// the vtk-gpu profile on each piece, composited as IceT does.
#pragma once

#include "PrecisionAuditImage.h"

#include "Json.h"

#include <array>
#include <string>
#include <vector>

class vtkCamera;
class vtkColorTransferFunction;
class vtkImageData;
class vtkPiecewiseFunction;

namespace pdvr
{
namespace audit
{

using Extent = std::array<int, 6>;

// vtkExtentTranslator::SplitExtent in block mode for every piece (the
// largest cell axis halved, z before y before x on ties; neighbours share
// a plane of points). False with *error when the extent cannot be split
// into that many pieces of at least one cell.
bool SplitExtent(const Extent& whole, int pieces, std::vector<Extent>* out, std::string* error);

// The sample distance VTK's GPU mapper uses in a ParaView still render of a
// piece (vtkSmartVolumeMapper locks it to the input spacing, automatic
// adjustment off): SpacingAdjustedSampleDistance of the piece's extent as a
// float, unless within 0.1% of the smart mapper's (sx + sy + sz) / 6.
double StillSampleDistance(const double spacing[3], const Extent& extent);

// The pieces' indices front first, as ParaView hands them to IceT
// (vtkOrderedCompositingHelper through vtkBlockSortHelper::Sort with a
// perspective camera at eye).
std::vector<int> FrontToBack(const std::vector<std::array<double, 6>>& bounds, const double eye[3]);

// The volume's scene as the real ranks and the simulation take it.
struct IceTScene
{
  vtkImageData* Image = nullptr;
  vtkPiecewiseFunction* Opacity = nullptr;
  vtkColorTransferFunction* Colour = nullptr;
  vtkCamera* Camera = nullptr;
  int Size[2] = { 0, 0 };
  double UnitDistance = 1.0;
};

// The emulated image of N ranks (k / 255 with 8-bit compositing) and its
// record. settings: the vtk-gpu profile's overrides for every piece, plus
// compositing=float (blend the pieces' float images in float, not IceT's
// bytes) and grouping=sequential; s > 0: each piece samples at the smallest
// spacing / s instead of ParaView's rule.
bool SimulateIceT(const IceTScene& scene, int ranks, const std::string& settings, double s,
  const std::vector<float>& jitter, RgbaImage* out, json::Value* record, std::string* error);

// Where the real ranks come from: mpiexec and pvbatch (full paths), the
// ranks' script, and how long they may take.
struct IceTTools
{
  std::string Mpiexec, Pvbatch, Script;
  double TimeoutSeconds = 600.0;
};

// The real composited image of N ranks of ParaView's stock Volume ('GPU
// Based') on this scene, read back from rank 0's window, and its record
// (ranks, piece extents and still-render sample distances, OpenGL strings,
// the command). Needs an X server like every renderer here. False with
// *error naming a failing rank and the end of its output.
bool RenderRealIceT(const IceTScene& scene, int ranks, const IceTTools& tools, RgbaImage* out,
  json::Value* record, std::string* error);

} // namespace audit
} // namespace pdvr

// Private to vtkSNRLandscape: its rows as they travel between MPI ranks
// (a flat array of doubles, seven per point) and the three outputs rank 0
// makes of them (the landscape image, the table, the features).
#pragma once

#include "Landscape.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkTable;

namespace vtkSNRLandscapeOutputs
{

// One rank's rows, flat: point, raw SNR, note, identical, seconds, from
// cache, back-end.
std::vector<double> PackRows(const std::vector<pdvr::LandscapeRow>& rows);

// Per plan point, from the rows of all ranks.
struct Columns
{
  std::vector<double> Raw, Clamped, Seconds;
  std::vector<int> Notes, FromCache, Backends;
};

// Empty string, or which point no rank computed. With allowMissing (a run
// stopped by an abort) such points are NaN with the note "not rendered".
std::string UnpackRows(
  const pdvr::LandscapePlan& plan, const std::vector<double>& gathered, Columns& out, bool allowMissing = false);

void FillLandscape(const Columns& c, vtkImageData* landscape);
void FillTable(const pdvr::LandscapePlan& plan, const Columns& c, vtkTable* table);
// The features of a 2-D landscape into the table; returns them as JSON.
std::string FillFeatures(const pdvr::LandscapeSpec& spec, const Columns& c, double rayLength, vtkTable* features);

// vtkSNRLandscapeCharts.cxx: port 3, SNR against p (column "p", then one
// column per s or q, +inf as NaN); port 4, the 10 dB iso-lines of SNR_dB
// over the landscape image and the lines p = 11 and p = 24 (cell array
// mark_p: 0 for an iso-line, else the p marked). Empty for a p-q-s volume.
void FillCurves(const pdvr::LandscapeSpec& spec, const Columns& c, vtkTable* curves);
void FillContours(const pdvr::LandscapeSpec& spec, vtkImageData* landscape, vtkPolyData* contours);

} // namespace vtkSNRLandscapeOutputs

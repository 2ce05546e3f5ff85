// The landscape's chart outputs (ports 3 and 4 of vtkSNRLandscape), as the
// CLI's figures draw it: SNR against p, one line per s (or q), and on the
// heat map the 10 dB iso-lines and the lines p = 11 and p = 24 (the
// significands of fp16/tf32 and fp32).
#include "vtkSNRLandscapeOutputs.h"

#include "NumberText.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkContourFilter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkSNRLandscapeOutputs
{

namespace
{
// Identical images (+inf) as NaN: a chart has no point at infinity, and a
// gap says "exact" better than a clipped value would.
double Finite(double v)
{
  return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}
}

void FillCurves(const pdvr::LandscapeSpec& spec, const Columns& c, vtkTable* curves)
{
  if (spec.Kind == pdvr::SweepKind::PQS)
  {
    return; // a volume of curves: the table (port 1) has them all
  }
  const bool pq = spec.Kind == pdvr::SweepKind::PQ;
  const size_t np = spec.P.size(), nx = pq ? spec.Q.size() : spec.S.size();
  vtkNew<vtkDoubleArray> p;
  p->SetName("p");
  for (int v : spec.P)
  {
    p->InsertNextValue(v);
  }
  curves->AddColumn(p);
  for (size_t x = 0; x < nx; ++x)
  {
    vtkNew<vtkDoubleArray> column;
    pdvr::TextStream name;
    if (pq)
    {
      name << "SNR_dB q=" << spec.Q[x];
    }
    else
    {
      name << "SNR_dB s=" << pdvr::FormatDouble(spec.S[x]);
    }
    column->SetName(name.str().c_str());
    for (size_t i = 0; i < np; ++i)
    {
      column->InsertNextValue(Finite(c.Clamped[x * np + i]));
    }
    curves->AddColumn(column);
  }
}

void FillContours(const pdvr::LandscapeSpec& spec, vtkImageData* landscape, vtkPolyData* contours)
{
  if (spec.Kind == pdvr::SweepKind::PQS || spec.P.size() < 2)
  {
    return;
  }
  // Iso-lines every 10 dB of the clamped SNR, +inf lifted just above the
  // highest finite value so that "exact" regions close their lines.
  vtkDataArray* snr = landscape->GetPointData()->GetArray("SNR_dB");
  vtkNew<vtkDoubleArray> field;
  field->SetName("SNR_dB");
  field->SetNumberOfTuples(snr->GetNumberOfTuples());
  double top = 0.0;
  for (vtkIdType i = 0; i < snr->GetNumberOfTuples(); ++i)
  {
    const double v = snr->GetComponent(i, 0);
    top = std::isfinite(v) ? std::max(top, v) : top;
  }
  for (vtkIdType i = 0; i < snr->GetNumberOfTuples(); ++i)
  {
    const double v = snr->GetComponent(i, 0);
    field->SetValue(i, std::isnan(v) ? 0.0 : std::isfinite(v) ? v : top + 10.0);
  }
  vtkNew<vtkImageData> lifted;
  lifted->ShallowCopy(landscape);
  lifted->GetPointData()->Initialize();
  lifted->GetPointData()->SetScalars(field);
  vtkNew<vtkContourFilter> iso;
  iso->SetInputData(lifted);
  int levels = 0;
  for (double v = 10.0; v <= top; v += 10.0)
  {
    iso->SetValue(levels++, v);
  }
  vtkNew<vtkPolyData> lines;
  if (levels > 0)
  {
    iso->Update();
    lines->ShallowCopy(iso->GetOutput());
  }
  vtkNew<vtkPoints> points;
  points->DeepCopy(lines->GetPoints() ? lines->GetPoints() : vtkNew<vtkPoints>().GetPointer());
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(lines->GetLines());
  vtkNew<vtkDoubleArray> level;
  level->SetName("SNR_dB");
  vtkNew<vtkIntArray> mark;
  mark->SetName("mark_p");
  vtkDataArray* isoValues = lines->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    level->InsertNextValue(isoValues ? isoValues->GetComponent(i, 0) : 0.0);
  }
  for (vtkIdType i = 0; i < cells->GetNumberOfCells(); ++i)
  {
    mark->InsertNextValue(0);
  }
  // The format marks: a line across the landscape at p = 11 and p = 24
  // where they lie in the p range (mark_p names them; SNR_dB is NaN there).
  double bounds[6];
  landscape->GetBounds(bounds);
  for (int p : { 11, 24 })
  {
    if (p < spec.P.front() || p > spec.P.back())
    {
      continue;
    }
    const vtkIdType a = points->InsertNextPoint(p, bounds[2], 0.0);
    const vtkIdType b = points->InsertNextPoint(p, bounds[3], 0.0);
    level->InsertNextValue(std::numeric_limits<double>::quiet_NaN());
    level->InsertNextValue(std::numeric_limits<double>::quiet_NaN());
    const vtkIdType ids[2] = { a, b };
    cells->InsertNextCell(2, ids);
    mark->InsertNextValue(p);
  }
  contours->SetPoints(points);
  contours->SetLines(cells);
  contours->GetPointData()->SetScalars(level);
  contours->GetCellData()->AddArray(mark);
}

} // namespace vtkSNRLandscapeOutputs

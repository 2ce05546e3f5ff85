#include "vtkSNRLandscapeOutputs.h"

#include "LandscapeFeatures.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <limits>

namespace vtkSNRLandscapeOutputs
{

namespace
{
constexpr int Fields = 7;

// Backend codes of the landscape's Backend array.
int BackendCode(const std::string& name)
{
  return name == "mpfr" ? 0 : name == "fast" ? 1 : name == "cache" ? 2 : -1;
}

const char* BackendNameOf(int code)
{
  return code == 0 ? "mpfr" : code == 1 ? "fast" : code == 2 ? "cache" : "?";
}

// Why an SNR is undefined, carried across ranks as a number.
int NoteCode(const pdvr::Fidelity& f)
{
  if (f.Defined)
  {
    return 0;
  }
  return f.Message.find("all zero") != std::string::npos ? 1
    : f.Message.find("not finite") != std::string::npos  ? 2
                                                          : 3;
}

const char* NoteText(int code)
{
  switch (code)
  {
    case 1:
      return "SNR undefined: the reference image is all zero";
    case 2:
      return "SNR undefined: the image has NaN or infinite pixels (the format overflowed)";
    case 3:
      return "SNR undefined";
    case 4:
      return "not rendered: the run was aborted (Apply again: the cache keeps the renders done)";
  }
  return "";
}

template <class ArrayT, class T>
vtkSmartPointer<ArrayT> Column(const char* name, const std::vector<T>& v)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (size_t i = 0; i < v.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), v[i]);
  }
  return a;
}

vtkSmartPointer<vtkDoubleArray> Doubles(const char* name, const std::vector<double>& v)
{
  return Column<vtkDoubleArray>(name, v);
}

vtkSmartPointer<vtkIntArray> Ints(const char* name, const std::vector<int>& v)
{
  return Column<vtkIntArray>(name, v);
}
}

std::vector<double> PackRows(const std::vector<pdvr::LandscapeRow>& rows)
{
  std::vector<double> out;
  out.reserve(rows.size() * Fields);
  for (const auto& row : rows)
  {
    out.insert(out.end(), { static_cast<double>(row.Point), row.Fid.SNRdB, static_cast<double>(NoteCode(row.Fid)),
                            row.Fid.Identical ? 1.0 : 0.0, row.Seconds, row.FromCache ? 1.0 : 0.0,
                            static_cast<double>(BackendCode(row.Backend)) });
  }
  return out;
}

std::string UnpackRows(const pdvr::LandscapePlan& plan, const std::vector<double>& all, Columns& c, bool allowMissing)
{
  const size_t n = plan.Points.size();
  c.Raw.assign(n, std::numeric_limits<double>::quiet_NaN());
  c.Clamped = c.Raw;
  c.Seconds.assign(n, 0.0);
  c.Notes.assign(n, 3);
  c.FromCache.assign(n, 0);
  c.Backends.assign(n, -1);
  std::vector<char> seen(n, 0);
  for (size_t i = 0; i + Fields <= all.size(); i += Fields)
  {
    const size_t p = static_cast<size_t>(all[i]);
    if (p >= n)
    {
      continue;
    }
    seen[p] = 1;
    c.Raw[p] = all[i + 1];
    c.Notes[p] = static_cast<int>(all[i + 2]);
    c.Clamped[p] = c.Notes[p] ? c.Raw[p] : std::max(0.0, c.Raw[p]);
    c.Seconds[p] = all[i + 4];
    c.FromCache[p] = static_cast<int>(all[i + 5]);
    c.Backends[p] = static_cast<int>(all[i + 6]);
  }
  for (size_t p = 0; p < n; ++p)
  {
    if (!seen[p] && allowMissing)
    {
      c.Notes[p] = 4;
    }
    else if (!seen[p])
    {
      return "landscape point " + std::to_string(p) + " was not computed by any rank";
    }
  }
  return std::string();
}

void FillLandscape(const Columns& c, vtkImageData* landscape)
{
  landscape->GetPointData()->SetScalars(Doubles("SNR_dB", c.Clamped));
  landscape->GetPointData()->AddArray(Doubles("SNR_raw_dB", c.Raw));
  landscape->GetPointData()->AddArray(Doubles("RenderSeconds", c.Seconds));
  landscape->GetPointData()->AddArray(Ints("FromCache", c.FromCache));
  landscape->GetPointData()->AddArray(Ints("Backend", c.Backends));
  vtkNew<vtkStringArray> names;
  names->SetName("BackendNames");
  names->InsertNextValue("0 mpfr, 1 fast, 2 cache");
  landscape->GetFieldData()->AddArray(names);
}

void FillTable(const pdvr::LandscapePlan& plan, const Columns& c, vtkTable* table)
{
  const size_t n = plan.Points.size();
  std::vector<double> pv(n), qv(n), sv(n), rp(n), rq(n), rs(n);
  for (size_t i = 0; i < n; ++i)
  {
    pv[i] = plan.Points[i].P;
    qv[i] = plan.Points[i].Q;
    sv[i] = plan.Points[i].S;
    const pdvr::RenderParameters& r = plan.References[plan.ReferenceOf[i]];
    rp[i] = r.P;
    rq[i] = r.Q;
    rs[i] = r.S;
  }
  table->AddColumn(Doubles("p", pv));
  table->AddColumn(Doubles("q", qv));
  table->AddColumn(Doubles("s", sv));
  table->AddColumn(Doubles("SNR_dB", c.Clamped));
  table->AddColumn(Doubles("SNR_raw_dB", c.Raw));
  table->AddColumn(Doubles("render_seconds", c.Seconds));
  vtkNew<vtkStringArray> backendColumn, noteColumn;
  backendColumn->SetName("backend");
  noteColumn->SetName("note");
  for (size_t i = 0; i < n; ++i)
  {
    backendColumn->InsertNextValue(BackendNameOf(c.Backends[i]));
    noteColumn->InsertNextValue(NoteText(c.Notes[i]));
  }
  table->AddColumn(backendColumn);
  table->AddColumn(Ints("from_cache", c.FromCache));
  table->AddColumn(Doubles("reference_p", rp));
  table->AddColumn(Doubles("reference_q", rq));
  table->AddColumn(Doubles("reference_s", rs));
  table->AddColumn(noteColumn);
}

std::string FillFeatures(const pdvr::LandscapeSpec& spec, const Columns& c, double rayLength, vtkTable* features)
{
  const bool pq = spec.Kind == pdvr::SweepKind::PQ;
  const std::vector<double> pAxis(spec.P.begin(), spec.P.end());
  const std::vector<double> xAxis = pq ? std::vector<double>(spec.Q.begin(), spec.Q.end()) : spec.S;
  const pdvr::LandscapeFeatures f = pdvr::ExtractFeatures(c.Clamped, pAxis, xAxis, pq, rayLength);
  const std::string json = pdvr::FeaturesToJson(f);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x, flat, start, k, m, res, plateau, ridge;
  for (const auto& col : f.Columns)
  {
    x.push_back(col.X);
    flat.push_back(col.FlatEnd);
    start.push_back(col.Start);
    k.push_back(col.Rise.Valid ? col.Rise.Coefficients[0] : nan);
    m.push_back(col.Rise.Valid ? col.Rise.Coefficients[1] : nan);
    res.push_back(col.Rise.Valid ? col.Rise.Residual : nan);
    plateau.push_back(col.Plateau);
    ridge.push_back(col.Ridge);
  }
  features->AddColumn(Doubles(pq ? "q" : "s", x));
  features->AddColumn(Doubles("flat_end_p", flat));
  features->AddColumn(Doubles("start_p", start));
  features->AddColumn(Doubles(pq ? "II_slope_db_per_bit" : "V_slope_db_per_bit", k));
  features->AddColumn(Doubles(pq ? "II_intercept_db" : "V_intercept_db", m));
  features->AddColumn(Doubles("rise_residual_db", res));
  features->AddColumn(Doubles("plateau_db", plateau));
  features->AddColumn(Doubles("ridge_p", ridge));
  // Where a value is NaN, why: the feature is not in the landscape's range.
  vtkNew<vtkStringArray> notes;
  notes->SetName("note");
  for (const auto& col : f.Columns)
  {
    notes->InsertNextValue(col.Note);
  }
  features->AddColumn(notes);
  vtkNew<vtkStringArray> text;
  text->SetName("FeaturesJSON");
  text->InsertNextValue(json);
  features->GetFieldData()->AddArray(text);
  return json;
}

} // namespace vtkSNRLandscapeOutputs

#include "PrecisionAuditImage.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace pdvr
{
namespace audit
{

RgbaImage FromVtk(vtkImageData* image)
{
  RgbaImage out;
  int dims[3] = { 0, 0, 0 };
  image->GetDimensions(dims);
  out.Width = dims[0];
  out.Height = dims[1];
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1];
  out.Rgba.assign(static_cast<size_t>(4 * n), 0.0);
  for (vtkIdType i = 0; scalars && i < n && scalars->GetNumberOfComponents() == 4; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      out.Rgba[static_cast<size_t>(4 * i + c)] = scalars->GetComponent(i, c);
    }
  }
  return out;
}

void ToVtk(const RgbaImage& image, vtkImageData* out)
{
  out->SetDimensions(image.Width, image.Height, 1);
  vtkNew<vtkDoubleArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(image.Width) * image.Height);
  std::copy(image.Rgba.begin(), image.Rgba.end(), rgba->GetPointer(0));
  out->GetPointData()->SetScalars(rgba);
}

bool SnrDb(const RgbaImage& reference, const RgbaImage& test, double* snr, std::string* error)
{
  double noise = 0.0, signal = 0.0;
  const size_t n = std::min(reference.Rgba.size(), test.Rgba.size());
  for (size_t i = 0; i + 3 < n; i += 4)
  {
    for (size_t c = 0; c < 3; ++c)
    {
      const double r = reference.Rgba[i + c];
      const double d = r - test.Rgba[i + c];
      noise += d * d;
      signal += r * r;
    }
  }
  if (signal == 0.0)
  {
    *error = "the reference image is black: the scene shows nothing (camera or transfer function?)";
    return false;
  }
  *snr = noise == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(signal / noise);
  return true;
}

void PixelAgreement(const RgbaImage& a, const RgbaImage& b, double* identical, int* largest)
{
  const size_t n = std::min(a.Rgba.size(), b.Rgba.size()) / 4;
  size_t same = 0;
  int worst = 0;
  for (size_t p = 0; p < n; ++p)
  {
    int d = 0;
    for (size_t c = 0; c < 4; ++c)
    {
      // nearbyint: ties to even, as numpy's round.
      const double qa = std::nearbyint(a.Rgba[4 * p + c] * 255.0);
      const double qb = std::nearbyint(b.Rgba[4 * p + c] * 255.0);
      d = std::max(d, static_cast<int>(std::fabs(qa - qb)));
    }
    same += d == 0 ? 1 : 0;
    worst = std::max(worst, d);
  }
  *identical = n ? static_cast<double>(same) / static_cast<double>(n) : 0.0;
  *largest = worst;
}

namespace
{
// The temporary name beside the target, and the rename that publishes it.
std::string Publish(const std::string& tmp, const std::string& path, bool ok)
{
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    return "could not write " + path;
  }
  return std::string();
}

std::string TemporaryName(const std::string& path)
{
  const size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  // The writer picks its format by the extension: keep it last.
  return folder + ".pdvr-" + name.substr(0, dot) + ".tmp" + (dot == std::string::npos ? "" : name.substr(dot));
}

std::string WriteRgb8(int width, int height, const std::vector<unsigned char>& rgb, const std::string& path)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("RGB");
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(rgb.begin(), rgb.end(), pixels->GetPointer(0));
  image->GetPointData()->SetScalars(pixels);
  const std::string tmp = TemporaryName(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(image);
  writer->Write();
  return Publish(tmp, path, writer->GetErrorCode() == 0);
}

unsigned char Display8(double v)
{
  // Clamped, x 255, + 0.5 and truncated: half up.
  return static_cast<unsigned char>(std::min(1.0, std::max(0.0, v)) * 255.0 + 0.5);
}
} // namespace

std::string WriteVti(const RgbaImage& image, const std::string& path)
{
  vtkNew<vtkImageData> vti;
  ToVtk(image, vti);
  const std::string tmp = TemporaryName(path);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(vti);
  writer->SetDataModeToBinary();
  return Publish(tmp, path, writer->Write() != 0);
}

std::string WritePng(const RgbaImage& image, const std::string& path)
{
  const size_t n = static_cast<size_t>(image.Width) * image.Height;
  std::vector<unsigned char> rgb(3 * n);
  for (size_t p = 0; p < n; ++p)
  {
    for (size_t c = 0; c < 3; ++c)
    {
      rgb[3 * p + c] = Display8(image.Rgba[4 * p + c]);
    }
  }
  return WriteRgb8(image.Width, image.Height, rgb, path);
}

std::string WriteErrorMap(const RgbaImage& reference, const RgbaImage& test, double scale, const std::string& path)
{
  const size_t n = static_cast<size_t>(reference.Width) * reference.Height;
  std::vector<unsigned char> rgb(3 * n);
  for (size_t p = 0; p < n; ++p)
  {
    double d = 0.0;
    for (size_t c = 0; c < 3; ++c)
    {
      d = std::max(d, std::fabs(test.Rgba[4 * p + c] - reference.Rgba[4 * p + c]));
    }
    const unsigned char grey = Display8(std::min(1.0, std::max(0.0, d * scale)));
    rgb[3 * p] = rgb[3 * p + 1] = rgb[3 * p + 2] = grey;
  }
  return WriteRgb8(reference.Width, reference.Height, rgb, path);
}

std::string WriteText(const std::string& text, const std::string& path)
{
  const std::string tmp = TemporaryName(path);
  bool ok = false;
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    ok = out.good();
  }
  return Publish(tmp, path, ok);
}

} // namespace audit
} // namespace pdvr

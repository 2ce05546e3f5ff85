// The audit's images and what it measures on them. Every image is
// premultiplied RGBA as doubles in [0, 1], 4 per pixel, row 0 at the
// bottom (how VTK reads a framebuffer back and how the precision mapper
// and the profile renderer write theirs), so any two compare pixel for
// pixel.
#pragma once

#include <string>
#include <vector>

class vtkImageData;

namespace pdvr
{
namespace audit
{

struct RgbaImage
{
  int Width = 0, Height = 0;
  std::vector<double> Rgba;
};

// A copy of a VTK image's 4-component point scalars.
RgbaImage FromVtk(vtkImageData* image);
// The image as vtkImageData (point array "RGBA", doubles): the layout of
// `precision-dvr render`'s .vti images, which `precision-dvr compare` reads.
void ToVtk(const RgbaImage& image, vtkImageData* out);

// SNR in dB over the colour channels (docs/numerics.md section 4):
// 10 log10(sum ref^2 / sum (ref - test)^2), +inf for identical colours.
// False with *error for a black reference (the scene shows nothing).
bool SnrDb(const RgbaImage& reference, const RgbaImage& test, double* snr, std::string* error);

// The share of pixels whose four 8-bit values (nearest, ties to even) agree,
// and the largest difference of one channel in 8-bit steps.
void PixelAgreement(const RgbaImage& a, const RgbaImage& b, double* identical, int* largest);

// Files, each written to a temporary name in the same folder first:
// the image as .vti (binary) and as an 8-bit RGB PNG over black (clamped,
// x 255, rounded half up), and the error map |test - ref| (largest colour
// channel) times scale as a grey PNG. Empty string or what failed.
std::string WriteVti(const RgbaImage& image, const std::string& path);
std::string WritePng(const RgbaImage& image, const std::string& path);
std::string WriteErrorMap(const RgbaImage& reference, const RgbaImage& test, double scale, const std::string& path);
// Text to a file, written whole or not at all.
std::string WriteText(const std::string& text, const std::string& path);

} // namespace audit
} // namespace pdvr

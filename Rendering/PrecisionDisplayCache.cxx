#include "PrecisionDisplayCache.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

namespace pdvr
{
namespace vtkglue
{

void DisplayCache::Show(vtkImageData* image, const std::string& frameKey, const std::string& sceneKey)
{
  int dims[3];
  image->GetDimensions(dims);
  const double* src = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetScalars())->GetPointer(0);
  this->Pixels.resize(static_cast<size_t>(dims[0]) * dims[1] * 4);
  for (size_t i = 0; i < this->Pixels.size(); ++i)
  {
    const double v = std::min(1.0, std::max(0.0, src[i]));
    this->Pixels[i] = static_cast<unsigned char>(std::lround(v * 255.0));
  }
  this->Size[0] = dims[0];
  this->Size[1] = dims[1];
  ++this->Version;
  this->Frame = frameKey;
  this->Scene = sceneKey;
}

void DisplayCache::Clear()
{
  this->Pixels.clear();
  this->Frame.clear();
}

void DisplayCache::Draw(vtkRenderer* ren, vtkVolume* vol)
{
  if (!this->Pixels.empty())
  {
    this->Screen.Draw(ren, vol, this->Size[0], this->Size[1], this->Pixels.data(), this->Version);
  }
}

void DisplayCache::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Screen.ReleaseGraphicsResources(win);
}

} // namespace vtkglue
} // namespace pdvr

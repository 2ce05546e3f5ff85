// Private to vtkPrecisionVolumeMapper: the image a render window shows, as
// the 8-bit copy that is drawn (the double image keeps full precision),
// with what it was cast from, so that a frame whose inputs did not change
// draws it again instead of casting.
#pragma once

#include "PrecisionImageDisplay.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkRenderer;
class vtkVolume;
class vtkWindow;

namespace pdvr
{
namespace vtkglue
{

class DisplayCache
{
public:
  // Shows image (RGBA doubles, clamped to [0, 1] and rounded to 8 bits),
  // cast from frameKey; sceneKey is frameKey without size and sampling.
  void Show(vtkImageData* image, const std::string& frameKey, const std::string& sceneKey);
  // Nothing to draw (after an error): the next frame casts.
  void Clear();
  // The next frame casts even if its key is the shown one's (after an error
  // elsewhere); the image stays on screen meanwhile.
  void ForgetFrameKey() { this->Frame.clear(); }

  bool Empty() const { return this->Pixels.empty(); }
  const std::string& FrameKey() const { return this->Frame; }
  const std::string& SceneKey() const { return this->Scene; }

  // Over the renderer's (tiled) viewport, blended premultiplied.
  void Draw(vtkRenderer* ren, vtkVolume* vol);
  void ReleaseGraphicsResources(vtkWindow* win);

private:
  std::vector<unsigned char> Pixels;
  int Size[2] = { 0, 0 };
  unsigned long long Version = 0; // bumped whenever Pixels change
  std::string Frame;
  std::string Scene;
  PrecisionImageDisplay Screen;
};

} // namespace vtkglue
} // namespace pdvr

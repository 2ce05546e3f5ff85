// Private to vtkPrecisionVolumeMapper: draws its 8-bit RGBA image over the
// renderer's (tiled) viewport, premultiplied, at the depth of the volume's
// centre, as vtkOpenGLRayCastImageDisplayHelper does, but texel for pixel:
// that helper maps the first and last texel centres onto the viewport's
// edges, so every screen pixel blends two neighbouring texels (a blur of
// half a pixel, and a tiled screenshot 40 dB from a direct render instead
// of identical). Here texel centre i falls on pixel centre i.
#pragma once

#include "vtkNew.h"

class vtkOpenGLHelper;
class vtkRenderer;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class PrecisionImageDisplay
{
public:
  PrecisionImageDisplay();
  ~PrecisionImageDisplay();
  PrecisionImageDisplay(const PrecisionImageDisplay&) = delete;
  PrecisionImageDisplay& operator=(const PrecisionImageDisplay&) = delete;

  // rgba: width x height x 4 bytes, rows from the bottom. An image smaller
  // than the viewport (a coarse interactive frame) is stretched over it,
  // linearly interpolated. version names the image's contents: a redraw of
  // the same version in the same context reuses the uploaded texture.
  void Draw(vtkRenderer* ren, vtkVolume* vol, int width, int height, const unsigned char* rgba,
    unsigned long long version);
  void ReleaseGraphicsResources(vtkWindow* win);

private:
  vtkNew<vtkTextureObject> Texture;
  vtkOpenGLHelper* Shader = nullptr;
  const void* UploadedContext = nullptr;
  unsigned long long UploadedVersion = 0;
  bool Uploaded = false;
};

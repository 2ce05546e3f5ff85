#include "PrecisionFixedPointGlue.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTransform.h"
#include "vtkType.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <vector>

namespace pdvr
{
namespace pipeline
{
namespace
{

ScalarKind KindOf(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return ScalarKind::UInt8;
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
      return ScalarKind::Int8;
    case VTK_UNSIGNED_SHORT:
      return ScalarKind::UInt16;
    case VTK_SHORT:
      return ScalarKind::Int16;
    case VTK_FLOAT:
      return ScalarKind::Float32;
    default:
      return ScalarKind::Other;
  }
}

// vtkFixedPointVolumeRayCastMapper::ComputeMatrices, with the same
// vtkTransform calls in the same order (so the products round alike), for a
// vtkVolume whose model-to-world matrix is the identity.
void ComputeMatrices(vtkImageData* image, vtkCamera* camera, int width, int height, FixedPointJob* job)
{
  // vtkViewport::ComputeAspect of a full viewport, pixel aspect 1.
  const double aspect[2] = { static_cast<double>(width) / static_cast<double>(height) * 1.0, 1.0 };
  vtkNew<vtkTransform> perspective;
  perspective->Identity();
  perspective->Concatenate(camera->GetProjectionTransformMatrix(aspect[0] / aspect[1], 0.0, 1.0));
  perspective->Concatenate(camera->GetViewTransformMatrix());
  vtkNew<vtkMatrix4x4> perspectiveMatrix;
  perspectiveMatrix->DeepCopy(perspective->GetMatrix());

  double origin[3], spacing[3];
  int extent[6];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetExtent(extent);
  double extentOrigin[3];
  for (int a = 0; a < 3; ++a)
  {
    extentOrigin[a] = origin[a] + extent[2 * a] * spacing[a];
  }
  vtkNew<vtkMatrix4x4> volumeMatrix; // identity
  vtkNew<vtkTransform> voxelsToView;
  voxelsToView->SetMatrix(volumeMatrix);
  vtkNew<vtkTransform> voxels;
  voxels->Identity();
  voxels->Translate(extentOrigin[0], extentOrigin[1], extentOrigin[2]);
  voxels->Scale(spacing[0], spacing[1], spacing[2]);
  voxelsToView->PreMultiply();
  voxelsToView->Concatenate(voxels->GetMatrix());
  vtkNew<vtkMatrix4x4> worldToVoxels;
  worldToVoxels->DeepCopy(voxelsToView->GetMatrix());
  worldToVoxels->Invert();
  voxelsToView->PostMultiply();
  voxelsToView->Concatenate(perspectiveMatrix);
  vtkNew<vtkMatrix4x4> toView, fromView;
  toView->DeepCopy(voxelsToView->GetMatrix());
  fromView->DeepCopy(toView);
  fromView->Invert();
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      job->VoxelsToView[4 * r + c] = toView->GetElement(r, c);
      job->ViewToVoxels[4 * r + c] = fromView->GetElement(r, c);
    }
  }
  // ComputeRowBounds: the camera position in voxels.
  double cam[4];
  camera->GetPosition(cam);
  cam[3] = 1.0;
  worldToVoxels->MultiplyPoint(cam, cam);
  if (cam[3] != 0.0)
  {
    cam[0] /= cam[3];
    cam[1] /= cam[3];
    cam[2] /= cam[3];
  }
  for (int a = 0; a < 3; ++a)
  {
    job->CameraInVoxels[a] = cam[a];
  }
}

// UpdateColorTable's GetTable calls (component 0, independent components).
std::string FillTables(vtkVolumeProperty* property, FixedPointJob* job)
{
  FixedPointTableLayout layout;
  std::string error = FixedPointTableLayoutFor(job->Kind, job->DoubleScalars, job->Range, &layout);
  if (!error.empty())
  {
    return error;
  }
  const int n = layout.Size;
  job->ColorTable.assign(3 * static_cast<size_t>(n), 0.0f);
  job->OpacityTable.assign(static_cast<size_t>(n), 0.0f);
  if (property->GetColorChannels(0) == 1)
  {
    std::vector<float> grey(static_cast<size_t>(n));
    property->GetGrayTransferFunction(0)->GetTable(job->Range[0], job->Range[1], n, grey.data());
    for (int i = 0; i < n; ++i)
    {
      job->ColorTable[3 * i] = job->ColorTable[3 * i + 1] = job->ColorTable[3 * i + 2] = grey[i];
    }
  }
  else
  {
    property->GetRGBTransferFunction(0)->GetTable(
      job->Range[0], job->Range[1], n, job->ColorTable.data());
  }
  property->GetScalarOpacity(0)->GetTable(job->Range[0], job->Range[1], n, job->OpacityTable.data());
  job->ScalarOpacityUnitDistance = property->GetScalarOpacityUnitDistance(0);
  return "";
}

} // namespace

std::string FixedPointJobFromVTK(vtkImageData* image, vtkVolumeProperty* property,
  vtkCamera* camera, int width, int height, double sampleDistance, FixedPointJob* job)
{
  if (!image || !property || !camera || !job)
  {
    return "the fixed-point emulation needs an image, a volume property and a camera";
  }
  vtkDataArray* scalars = image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    return "the fixed-point emulation needs point scalars with one component";
  }
  if (width < 1 || height < 1)
  {
    return "bad image size " + std::to_string(width) + "x" + std::to_string(height);
  }
  *job = FixedPointJob();
  image->GetDimensions(job->Dimensions);
  image->GetSpacing(job->Spacing);
  const vtkIdType n = scalars->GetNumberOfTuples();
  if (n != static_cast<vtkIdType>(job->Dimensions[0]) * job->Dimensions[1] * job->Dimensions[2])
  {
    return "the scalar array does not match the image dimensions";
  }
  job->Kind = KindOf(scalars->GetDataType());
  job->DoubleScalars = scalars->GetDataType() == VTK_DOUBLE;
  // ComputeGradients: the threaded integer estimator for these four types
  // only (VTK_SIGNED_CHAR takes the generic one).
  const int type = scalars->GetDataType();
  job->GradientEstimator = type == VTK_UNSIGNED_CHAR || type == VTK_CHAR || type == VTK_UNSIGNED_SHORT ||
      type == VTK_SHORT
    ? FixedPointGradientEstimator::IntegerSlabs
    : FixedPointGradientEstimator::Generic;
  job->GradientThreads = 1;
  job->Voxels.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    job->Voxels[static_cast<size_t>(i)] = scalars->GetComponent(i, 0);
  }
  scalars->GetRange(job->Range, 0);
  job->SampleDistance = sampleDistance;
  job->Width = width;
  job->Height = height;
  ComputeMatrices(image, camera, width, height, job);
  return FillTables(property, job);
}

std::string FixedPointLightingFromVTK(
  vtkVolumeProperty* property, vtkCamera* camera, vtkLightCollection* lights, FixedPointLighting* lighting)
{
  *lighting = FixedPointLighting();
  if (!property || !camera)
  {
    return "the fixed-point emulation's lighting needs a volume property and a camera";
  }
  lighting->Shade = property->GetShade(0) != 0;
  lighting->Ambient = property->GetAmbient(0);
  lighting->Diffuse = property->GetDiffuse(0);
  lighting->Specular = property->GetSpecular(0);
  lighting->SpecularPower = property->GetSpecularPower(0);
  lighting->TwoSided = true;
  camera->GetPosition(lighting->CameraPosition);
  camera->GetFocalPoint(lighting->CameraFocalPoint);
  if (!lights || lights->GetNumberOfItems() == 0)
  {
    // vtkRenderer::CreateLight's headlight, placed on the camera.
    FixedPointLight headlight;
    camera->GetPosition(headlight.Position);
    camera->GetFocalPoint(headlight.FocalPoint);
    lighting->Lights.push_back(headlight);
    return "";
  }
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    FixedPointLight l;
    light->GetTransformedPosition(l.Position);
    light->GetTransformedFocalPoint(l.FocalPoint);
    light->GetAmbientColor(l.AmbientColor);
    light->GetDiffuseColor(l.DiffuseColor);
    light->GetSpecularColor(l.SpecularColor);
    l.Intensity = light->GetIntensity();
    lighting->Lights.push_back(l);
  }
  if (lighting->Lights.empty() && lighting->Shade)
  {
    return "Shade with every light switched off: VTK's fixed-point mapper builds no shading table then";
  }
  return "";
}

} // namespace pipeline
} // namespace pdvr

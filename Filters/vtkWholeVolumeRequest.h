// The update request of the filters that render whole images (landscape,
// reference comparison, remote fit, audit job): every rank needs the whole volume,
// so each asks for the whole extent as piece 0 of 1, exactly.
#ifndef vtkWholeVolumeRequest_h
#define vtkWholeVolumeRequest_h

#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

inline void vtkRequestWholeVolume(vtkInformation* inInfo)
{
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::EXACT_EXTENT(), 1);
}

#endif

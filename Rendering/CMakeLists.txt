vtk_module_add_module(PrecisionDVR::Rendering
  CLASSES vtkPipelineProfileRenderer vtkPrecisionCameraSettings vtkPrecisionRenderSettings vtkPrecisionSceneSettings vtkPrecisionTransferFunction vtkPrecisionVolumeMapper
  SOURCES PrecisionBackgroundCaster.cxx PrecisionCast.cxx PrecisionDisplayCache.cxx PrecisionFixedPointGlue.cxx
    PrecisionFramePlanner.cxx PrecisionFunctionConversion.cxx PrecisionImageDisplay.cxx PrecisionProfileCast.cxx
    PrecisionSceneSupport.cxx vtkPrecisionVolumeMapperFrames.cxx
  PRIVATE_HEADERS PrecisionBackgroundCaster.h PrecisionCast.h PrecisionDisplayCache.h PrecisionFixedPointGlue.h
    PrecisionFramePlanner.h PrecisionFunctionConversion.h PrecisionImageDisplay.h PrecisionProfileCast.h
    PrecisionSceneSupport.h vtkPrecisionVolumeMapperInternals.h)
vtk_module_link(PrecisionDVR::Rendering PUBLIC PrecisionDVR::BaseSettings PRIVATE PrecisionDVR::BasePipeline PrecisionDVR::BaseRender PrecisionDVR::BaseVolume PrecisionDVR::BaseIO)
vtk_module_compile_options(PrecisionDVR::Rendering PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})

# VTK's wrappers (Python, ParaView's client-server) read
# vtkPrecisionRenderSettings.h but do not track the settings table it
# expands (Base/Settings/RenderSettings.h): after a change to the table an
# incremental build would keep wrappers without the new settings. So the
# table is a configure dependency, and configuring touches the header when
# the table's contents changed: the wrappers are then regenerated in the
# same build.
set(precisiondvr_settings_table "${PROJECT_SOURCE_DIR}/Base/Settings/RenderSettings.h")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${precisiondvr_settings_table}")
file(SHA256 "${precisiondvr_settings_table}" precisiondvr_settings_table_hash)
if (NOT precisiondvr_settings_table_hash STREQUAL "${PRECISIONDVR_WRAPPED_SETTINGS_TABLE}")
  file(TOUCH "${CMAKE_CURRENT_SOURCE_DIR}/vtkPrecisionRenderSettings.h")
  set(PRECISIONDVR_WRAPPED_SETTINGS_TABLE "${precisiondvr_settings_table_hash}" CACHE INTERNAL
    "The settings table's hash the wrappers were last made from")
endif ()

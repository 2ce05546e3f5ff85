set(pipeline_sources PipelineProfile.cxx GpuRayCaster.cxx GpuTexturing.cxx ImageOutput.cxx)
# (while the fixed-point emulation is being written)
foreach (f IN ITEMS FixedPointRayCaster.cxx FixedPointRayCasterLoop.cxx)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
    list(APPEND pipeline_sources ${f})
  endif ()
endforeach ()
precisiondvr_base_room(Pipeline
  SOURCES ${pipeline_sources}
  DEPENDS Text Arithmetic Render
  LIBRARIES Threads::Threads)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

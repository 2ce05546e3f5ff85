precisiondvr_base_room(Render
  SOURCES RayCastRenderer.cxx RayGeometry.cxx RayIntegrator.cxx RayIntegratorSimd.cxx SampleRegion.cxx
    ScenePreparation.cxx
    TransferFunction.cxx WorkerThreads.cxx
  DEPENDS Text Arithmetic
  LIBRARIES Threads::Threads)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

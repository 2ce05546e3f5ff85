precisiondvr_base_room(Study
  SOURCES Advice.cxx ContentHash.cxx ErrorModel.cxx ImageFidelity.cxx InstanceModel.cxx Landscape.cxx LandscapeFeatures.cxx
    Minimize.cxx OctaveModel.cxx
    RenderCache.cxx
  DEPENDS Text Arithmetic IO
  PRIVATE_LIBRARIES ZLIB::ZLIB OpenSSL::Crypto)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

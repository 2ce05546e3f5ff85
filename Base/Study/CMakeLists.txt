# The descriptor model the project ships (Data/descriptor-model.json), as
# a compiled-in string: configure runs again when the file changes.
# (Relative to this file: Testing/Sanitizers builds the rooms as a project of its own.)
set(precisiondvr_descriptor_model "${CMAKE_CURRENT_LIST_DIR}/../../Data/descriptor-model.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${precisiondvr_descriptor_model}")
file(READ "${precisiondvr_descriptor_model}" PRECISIONDVR_DESCRIPTOR_MODEL_JSON)
configure_file(ShippedDescriptorModelData.cxx.in "${CMAKE_CURRENT_BINARY_DIR}/ShippedDescriptorModelData.cxx" @ONLY)
precisiondvr_base_room(Study
  SOURCES Advice.cxx ContentHash.cxx ErrorModel.cxx ImageFidelity.cxx InstanceModel.cxx Landscape.cxx LandscapeFeatures.cxx
    Minimize.cxx OctaveModel.cxx
    RenderCache.cxx SceneDescriptors.cxx "${CMAKE_CURRENT_BINARY_DIR}/ShippedDescriptorModelData.cxx"
  DEPENDS Text Arithmetic IO
  PRIVATE_LIBRARIES ZLIB::ZLIB OpenSSL::Crypto)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

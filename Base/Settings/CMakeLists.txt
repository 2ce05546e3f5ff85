precisiondvr_base_room(Settings
  SOURCES CameraSettings.cxx RenderSettings.cxx
  DEPENDS Text Arithmetic IO Pipeline)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

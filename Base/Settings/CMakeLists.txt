precisiondvr_base_room(Settings
  SOURCES CameraSettings.cxx RenderSettings.cxx
  DEPENDS Text Arithmetic IO Pipeline
  PUBLIC_HEADERS CameraSettings.h RenderSettings.h)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

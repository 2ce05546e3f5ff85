precisiondvr_base_room(Text
  SOURCES NumberText.cxx)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

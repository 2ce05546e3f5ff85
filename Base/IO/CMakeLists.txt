precisiondvr_base_room(IO
  SOURCES ColourMapJson.cxx Json.cxx MetaImageHeader.cxx VolumeHeaders.cxx
  DEPENDS Text)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

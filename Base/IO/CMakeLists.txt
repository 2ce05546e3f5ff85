precisiondvr_base_room(IO
  SOURCES ColourMapJson.cxx Json.cxx MetaImageHeader.cxx RawVolume.cxx VolumeHeaders.cxx
  DEPENDS Text
  PRIVATE_LIBRARIES ZLIB::ZLIB)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

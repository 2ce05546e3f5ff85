precisiondvr_base_room(Volume
  SOURCES AnalyticVolumes.cxx FixedPointQuantizer.cxx
  DEPENDS Text)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

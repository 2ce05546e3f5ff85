precisiondvr_base_room(Arithmetic
  SOURCES FastArithmetic.cxx MpfrArithmetic.cxx NumberFormat.cxx RootPow.cxx
  DEPENDS Text
  LIBRARIES PkgConfig::MPFR PkgConfig::GMP
  PUBLIC_HEADERS NumberFormat.h)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)

# OMPL 1.5.2's CMake config defines variables only (no imported target). Wrap them in an
# INTERFACE target so our build and our installed package config link OMPL the same way.
# OMPL >= 1.7 exports ompl::ompl itself; then this file does nothing.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

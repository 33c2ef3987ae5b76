# ompl::ompl: OMPL as one imported target. OMPL 1.5 (Debian 12) gives only
# OMPL_INCLUDE_DIRS and OMPL_LIBRARIES; later versions export ompl::ompl
# themselves, and then this file does nothing. Included after
# find_package(ompl) by planners/CMakeLists.txt and by an installed
# uavbenchConfig.cmake alike, so both name the same target.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED GLOBAL)
  # Global, so that every room linking uavbench_planners resolves it. Imported
  # include directories are system ones: OMPL's warnings stay out of ours.
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

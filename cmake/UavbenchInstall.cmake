# `cmake --install build --prefix PREFIX`: the rooms' libraries as
# uavbench::core ... uavbench::report (rl's four rooms as uavbench::rl_nn,
# rl_replay, rl_agents, rl_training, and all of them as uavbench::rl), the
# command line as uavbench::cli and uavbench::cli_main, the uavbench
# program, the headers and the CMake package, so that another project's
# find_package(uavbench) builds a uavbench program with methods of its own
# (examples/, docs/adding-an-agent.md).
# Each room installs its target (uavbench_install_target); this file the rest.
include(CMakePackageConfigHelpers)

# The headers are C++20 (the tree sets CMAKE_CXX_STANDARD to it already, so
# its own flags stay as they are).
target_compile_features(uavbench_core INTERFACE cxx_std_20)
# What a user of the installed libraries must share with every unit of the
# tree (CMakeLists.txt): Eigen's stack limit, and the alignment that our
# -march=native gave Eigen's fixed-size types and heap blocks, as numbers
# (cmake/UavbenchEigenAlignment.cmake), so that its structs are laid out as
# ours without our CPU flags. Only for the installed targets: the tree has
# the limit from add_compile_definitions and the alignment from its flags.
include(cmake/UavbenchEigenAlignment.cmake)
uavbench_probe_eigen_alignment()
target_compile_definitions(uavbench_core INTERFACE
  $<INSTALL_INTERFACE:EIGEN_STACK_ALLOCATION_LIMIT=${UAVBENCH_EIGEN_STACK_ALLOCATION_LIMIT}>
  $<INSTALL_INTERFACE:EIGEN_MAX_ALIGN_BYTES=${UAVBENCH_EIGEN_MAX_ALIGN_BYTES}>
  $<INSTALL_INTERFACE:EIGEN_MAX_STATIC_ALIGN_BYTES=${UAVBENCH_EIGEN_MAX_STATIC_ALIGN_BYTES}>)
if(UAVBENCH_SANITIZE)
  target_compile_options(uavbench_core INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  target_link_options(uavbench_core INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()

# Headers: the sources' and the configured ones of the build tree
# (build/include/uavbench/..., e.g. core/version.hpp), which may be none.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/uavbench
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include)
install(DIRECTORY ${PROJECT_BINARY_DIR}/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

# The package: PREFIX/lib/cmake/uavbench/uavbenchConfig.cmake finds what the
# targets link and includes uavbenchTargets.cmake.
set(UAVBENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/uavbench)
install(EXPORT uavbenchTargets NAMESPACE uavbench:: DESTINATION ${UAVBENCH_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/uavbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/uavbenchConfig.cmake
  INSTALL_DESTINATION ${UAVBENCH_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the interfaces.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/uavbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/uavbenchConfig.cmake
  ${PROJECT_BINARY_DIR}/uavbenchConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/UavbenchOmpl.cmake
  DESTINATION ${UAVBENCH_INSTALL_CMAKEDIR})

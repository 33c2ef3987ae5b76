# Vehicle tracking: the tilted hexarotor, rotor allocation, the backstepping
# controller, the reference built from a path, the tracker and the vehicle
# file (docs/hexarotor.md). Knows the scene's Path, nothing of learning,
# planning or suites.
add_library(uavbench_tracking
  hexarotor_params.cpp
  rotor_allocation.cpp
  hexarotor_model.cpp
  quintic_spline.cpp
  path_reference.cpp
  backstepping_controller.cpp
  path_tracker.cpp
  tracking_csv.cpp
  vehicle_file.cpp)
target_include_directories(uavbench_tracking PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_tracking PUBLIC uavbench_env Eigen3::Eigen PRIVATE yaml-cpp)
add_library(uavbench::tracking ALIAS uavbench_tracking)
uavbench_install_target(uavbench_tracking tracking)

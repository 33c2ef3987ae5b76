# Built-in scenes are compiled into the library so that the program finds
# them wherever it runs from.
file(GLOB scene_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.yaml)
list(SORT scene_files)
set(builtin_entries "")
foreach(scene_file ${scene_files})
  get_filename_component(scene_name ${scene_file} NAME_WE)
  file(READ ${scene_file} scene_text)
  string(APPEND builtin_entries "    {\"${scene_name}\", R\"uavbench_scene(${scene_text})uavbench_scene\"},\n")
endforeach()
configure_file(builtin_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp @ONLY)

add_library(uavbench_env
  scene.cpp
  scene_file.cpp
  reward.cpp
  collision_world.cpp
  obstacle_view.cpp
  uav_environment.cpp
  path.cpp
  replay.cpp
  query.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp)
target_include_directories(uavbench_env PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavbench_env PUBLIC uavbench_core Eigen3::Eigen PRIVATE fcl)
add_library(uavbench::env ALIAS uavbench_env)
uavbench_install_target(uavbench_env env)

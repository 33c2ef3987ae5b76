# MuJoCo locomotion tasks in the manner of Gymnasium's -v4 Hopper, Walker2d,
# HalfCheetah and Ant (docs/mujoco.md). Uses core only (docs/layout.md).

# The models are compiled into the library, as env/ does with its scenes, so
# that the program finds them wherever it runs from. An edited model reruns
# CMake, which embeds it anew.
file(GLOB model_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.xml)
list(SORT model_files)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${model_files})
set(builtin_entries "")
foreach(model_file ${model_files})
  get_filename_component(model_name ${model_file} NAME_WE)
  file(READ ${model_file} model_text)
  string(APPEND builtin_entries "    {\"${model_name}\", R\"uavbench_model(${model_text})uavbench_model\"},\n")
endforeach()
configure_file(builtin_models.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp @ONLY)

add_library(uavbench_mujoco
  portable_random.cpp
  hopper.cpp
  walker2d.cpp
  halfcheetah.cpp
  ant.cpp
  locomotion_tasks.cpp
  velocity_goal.cpp
  mujoco_environment.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp)
target_include_directories(uavbench_mujoco PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Public: the headers hand out mjModel and mjData.
target_link_libraries(uavbench_mujoco PUBLIC uavbench_core mujoco::mujoco)
add_library(uavbench::mujoco ALIAS uavbench_mujoco)
uavbench_install_target(uavbench_mujoco mujoco)

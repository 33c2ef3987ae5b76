# Checks that every source and header includes only the rooms its own room
# may use (docs/layout.md):
#   core <- {env, mujoco}; env <- {rl, planners, eval/tracking}; mujoco <- rl
#   {rl, planners, eval/tracking} <- eval/queries <- eval/suite <- eval/report <- eval/cli
# Run as: cmake -DROOT=<source tree> -P check_includes.cmake
# Prints one line per forbidden include and fails if there is any.
if(NOT ROOT)
  message(FATAL_ERROR "check_includes: pass -DROOT=<source tree>")
endif()

# room;the rooms it may include (itself included)
set(rules
  "core|core"
  "env|core env"
  "mujoco|core mujoco"
  "rl|core env mujoco rl"
  "planners|core env planners"
  "eval/tracking|core env eval/tracking"
  "eval/queries|core env eval/tracking eval/queries"
  "eval/suite|core env mujoco rl planners eval/tracking eval/queries eval/suite"
  "eval/report|core env mujoco rl planners eval/tracking eval/queries eval/suite eval/report"
  "eval/cli|core env mujoco rl planners eval/tracking eval/queries eval/suite eval/report eval/cli")

set(violations 0)
set(checked 0)
foreach(rule ${rules})
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 room)
  list(GET parts 1 allowed)
  string(REPLACE " " ";" allowed "${allowed}")
  file(GLOB_RECURSE files
    ${ROOT}/${room}/*.cpp ${ROOT}/${room}/*.hpp ${ROOT}/${room}/*.in
    ${ROOT}/include/uavbench/${room}/*.hpp)
  foreach(file ${files})
    # eval/'s own rooms are checked under their own rule, not eval's.
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"uavbench/")
    foreach(line ${includes})
      string(REGEX REPLACE ".*\"uavbench/([^\"]*)/[^/\"]+\".*" "\\1" target_room "${line}")
      list(FIND allowed "${target_room}" found)
      if(found EQUAL -1)
        file(RELATIVE_PATH shown ${ROOT} ${file})
        message("${shown}: room '${room}' may not include ${target_room}: ${line}")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "check_includes: no sources under ${ROOT}")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "check_includes: ${violations} include(s) against the dependency rule")
endif()
message(STATUS "check_includes: ${checked} files follow the dependency rule")

# Checks that every source and header includes only the rooms its own room
# may use (docs/layout.md):
#   core <- {env, mujoco}; env <- {rl, planners, eval/tracking}; mujoco <- rl
#   {rl, planners, eval/tracking} <- eval/queries <- eval/suite <- eval/report <- eval/cli
# and inside rl: rl/nn <- rl/replay <- rl/agents <- rl/training, where
# rl/nn knows only core and rl/training is the one that knows env and mujoco.
# A source or header directly in rl/ or include/uavbench/rl/ belongs to
# none of rl's rooms and is refused too.
# Run as: cmake -DROOT=<source tree> -P check_includes.cmake
# Prints one line per forbidden include and fails if there is any.
if(NOT ROOT)
  message(FATAL_ERROR "check_includes: pass -DROOT=<source tree>")
endif()

# Those above rl may use all of its rooms.
set(rl "rl/nn rl/replay rl/agents rl/training")
# room|the rooms it may include (itself included)
set(rules
  "core|core"
  "env|core env"
  "mujoco|core mujoco"
  "rl/nn|core rl/nn"
  "rl/replay|core rl/nn rl/replay"
  "rl/agents|core rl/nn rl/replay rl/agents"
  "rl/training|core env mujoco ${rl}"
  "planners|core env planners"
  "eval/tracking|core env eval/tracking"
  "eval/queries|core env eval/tracking eval/queries"
  "eval/suite|core env mujoco ${rl} planners eval/tracking eval/queries eval/suite"
  "eval/report|core env mujoco ${rl} planners eval/tracking eval/queries eval/suite eval/report"
  "eval/cli|core env mujoco ${rl} planners eval/tracking eval/queries eval/suite eval/report eval/cli")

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
    # eval/'s and rl/'s own rooms are checked under their own rule (a
    # folder holding rooms has no rule of its own).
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

# rl/ holds only its rooms: a file left beside them would be checked by no
# rule above (and is named by no room's CMake target).
file(GLOB loose LIST_DIRECTORIES false
  ${ROOT}/rl/*.cpp ${ROOT}/rl/*.hpp ${ROOT}/include/uavbench/rl/*.hpp)
foreach(file ${loose})
  file(RELATIVE_PATH shown ${ROOT} ${file})
  message("${shown}: lies in no room of rl (${rl}): move it into the room its includes allow")
  math(EXPR violations "${violations} + 1")
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "check_includes: no sources under ${ROOT}")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "check_includes: ${violations} include(s) or file(s) against the dependency rule")
endif()
message(STATUS "check_includes: ${checked} files follow the dependency rule")

# uavbench_layout_refusals(CHECK FIXTURE "Name|expected output" ...)
# Runs the check CHECK (a script here) on the fixture FIXTURE (a folder
# here) once per case: the test layout.Name passes when the check prints
# the expected line, so that a check which stopped looking fails.
function(uavbench_layout_refusals check fixture)
  foreach(case ${ARGN})
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 expected)
    add_test(NAME layout.${name}
      COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/${fixture} -P ${CMAKE_CURRENT_SOURCE_DIR}/${check})
    set_tests_properties(layout.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
  endforeach()
endfunction()

# The dependency rule of docs/layout.md, checked on the includes of every
# room; and on a fixture that breaks each rule once, among them those of
# rl's rooms (nn <- replay <- agents <- training, only training knowing an
# environment); the count shows that the includes each room may use pass.
add_test(NAME layout.IncludesFollowTheDependencyRule
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
uavbench_layout_refusals(check_includes.cmake violation
  "RefusesAnIncludeAgainstTheRule|env/reaches_up.cpp: room 'env' may not include rl"
  "RefusesNnIncludingReplay|rl/nn/reaches_up.cpp: room 'rl/nn' may not include rl/replay:"
  "RefusesNnIncludingTheScene|rl/nn/reaches_up.cpp: room 'rl/nn' may not include env:"
  "RefusesReplayIncludingAgents|include/uavbench/rl/replay/reaches_up.hpp: room 'rl/replay' may not include rl/agents:"
  "RefusesReplayIncludingTraining|include/uavbench/rl/replay/reaches_up.hpp: room 'rl/replay' may not include rl/training:"
  "RefusesAgentsIncludingTraining|rl/agents/reaches_up.cpp: room 'rl/agents' may not include rl/training:"
  "RefusesAgentsIncludingTheScene|rl/agents/reaches_up.cpp: room 'rl/agents' may not include env:"
  "RefusesAgentsIncludingMujoco|rl/agents/reaches_up.cpp: room 'rl/agents' may not include mujoco:"
  "RefusesTrainingIncludingPlanners|rl/training/reaches_across.cpp: room 'rl/training' may not include planners:"
  "RefusesAFileInNoRoomOfRl|rl/in_no_room.cpp: lies in no room of rl"
  "RefusesOnlyTheForbiddenIncludes|check_includes: 10 include[(]s[)] or file[(]s[)] against")

# Comments cite the project's own docs/, never notes kept outside the
# repository, and every cited page and section exists (docs/conventions.md,
# "Comments cite the project's docs"); and once on a fixture that breaks
# each rule, so that the check can be seen to fail.
add_test(NAME layout.DocsCitationsStayInTheRepository
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_citations.cmake)
uavbench_layout_refusals(check_doc_citations.cmake citation_violation
  "RefusesANoteOutsideTheRepository|env/cites_outside.cpp: cites a note outside the repository"
  "RefusesACitedPageThatDoesNotExist|env/cites_outside.cpp: cites docs/missing[.]md, which does not exist"
  "RefusesACitedSectionThatDoesNotExist|env/cites_outside.cpp: cites section \"No such section\" of docs/present[.]md")

# The dependency rule of docs/layout.md, checked on the includes of every
# room; and once on a fixture that breaks it, so that the check can fail.
add_test(NAME layout.IncludesFollowTheDependencyRule
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
add_test(NAME layout.RefusesAnIncludeAgainstTheRule
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(layout.RefusesAnIncludeAgainstTheRule PROPERTIES
  PASS_REGULAR_EXPRESSION "env/reaches_up.cpp: room 'env' may not include rl")
# The rooms of rl (nn <- replay <- agents <- training, only training knowing
# an environment), each rule broken once by the same fixture; the count
# shows that the includes each room may use pass.
foreach(case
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
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expected)
  add_test(NAME layout.${name}
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
  set_tests_properties(layout.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endforeach()

# Comments cite the project's own docs/, never notes kept outside the
# repository, and every cited page and section exists (docs/conventions.md,
# "Comments cite the project's docs"); and once on a fixture that breaks
# each rule, so that the check can be seen to fail.
add_test(NAME layout.DocsCitationsStayInTheRepository
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_citations.cmake)
foreach(case
    "RefusesANoteOutsideTheRepository|env/cites_outside.cpp: cites a note outside the repository"
    "RefusesACitedPageThatDoesNotExist|env/cites_outside.cpp: cites docs/missing[.]md, which does not exist"
    "RefusesACitedSectionThatDoesNotExist|env/cites_outside.cpp: cites section \"No such section\" of docs/present[.]md")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expected)
  add_test(NAME layout.${name}
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/citation_violation -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_citations.cmake)
  set_tests_properties(layout.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endforeach()

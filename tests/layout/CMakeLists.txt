# The dependency rule of docs/layout.md, checked on the includes of every
# room; and once on a fixture that breaks it, so that the check can fail.
add_test(NAME layout.IncludesFollowTheDependencyRule
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
add_test(NAME layout.RefusesAnIncludeAgainstTheRule
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(layout.RefusesAnIncludeAgainstTheRule PROPERTIES
  PASS_REGULAR_EXPRESSION "env/reaches_up.cpp: room 'env' may not include rl")

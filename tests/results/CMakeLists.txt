# The committed results regenerate from a fresh clone: no committed report
# reads a file git does not track (check_report_inputs.cmake); and once on
# a fixture whose figure plots an untracked file, so that the check can fail.
add_test(NAME results.CommittedReportsReadOnlyTrackedFiles
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_inputs.cmake)
set_tests_properties(results.CommittedReportsReadOnlyTrackedFiles PROPERTIES
  SKIP_REGULAR_EXPRESSION "is not a git checkout")
add_test(NAME results.RefusesAFigureOfAnUntrackedFile
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/untracked_input
          -DTRACKED=${CMAKE_CURRENT_SOURCE_DIR}/untracked_input/tracked.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_inputs.cmake)
set_tests_properties(results.RefusesAFigureOfAnUntrackedFile PROPERTIES
  PASS_REGULAR_EXPRESSION "tracking_env2[.]svg[.]gp plots results/demo/cells/sac/env2/seed-2/eval/tracking[.]csv, which git does not track")

# One harness per reader of user input (docs/guarantees: "Fuzzing").
# With UAVBENCH_FUZZ (clang): libFuzzer programs, run by scripts/fuzz.sh.
# Without: each harness is linked with replay_main.cpp, and ctest runs the
# committed corpus and crash reproducers through it, in every build.
set(uavbench_fuzz_harnesses
  scene:uavbench_env
  suite:uavbench_suite
  vehicle:uavbench_tracking
  path:uavbench_env
  settings:uavbench_core
  checkpoint:uavbench_rl)
foreach(entry ${uavbench_fuzz_harnesses})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 harness)
  list(GET parts 1 library)
  if(UAVBENCH_FUZZ)
    add_executable(${harness}_fuzzer ${harness}_fuzzer.cpp)
    target_link_options(${harness}_fuzzer PRIVATE -fsanitize=fuzzer)
    set(replay_flags -runs=0)
  else()
    add_executable(${harness}_fuzzer ${harness}_fuzzer.cpp replay_main.cpp)
    set(replay_flags)
  endif()
  target_link_libraries(${harness}_fuzzer PRIVATE ${library})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
  endif()
  add_test(NAME fuzz_inputs_${harness} COMMAND ${harness}_fuzzer ${replay_flags} ${inputs})
endforeach()

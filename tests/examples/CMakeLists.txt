# The examples/ as their users build them: uavbench installed into a staging
# prefix, then each example configured, built and run against it alone
# (find_package(uavbench)), so that a missing header, export or dependency
# of the installed package fails here. A few minutes at most: each example
# is one source file.
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_test(NAME examples.InstallIntoAStagingPrefix
  COMMAND ${CMAKE_COMMAND} -E env --unset=DESTDIR
          ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${stage})
set_tests_properties(examples.InstallIntoAStagingPrefix PROPERTIES
  FIXTURES_SETUP uavbench_stage TIMEOUT 120)

foreach(example custom-planner custom-agent custom-environment)
  add_test(NAME examples.${example}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_example.sh ${example}
            ${PROJECT_SOURCE_DIR}/examples/${example} ${CMAKE_CURRENT_BINARY_DIR}/${example} ${stage}
            ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(examples.${example} PROPERTIES FIXTURES_REQUIRED uavbench_stage TIMEOUT 600)
endforeach()

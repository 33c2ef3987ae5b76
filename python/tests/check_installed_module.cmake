# python.InstalledModuleImports: `cmake --install` into STAGE, then
# `import uavbench` from the staged packages folder alone (not the build
# tree), and one step of an environment.
# Run as: cmake -DBUILD=... -DSTAGE=... -DPACKAGES=... -DPYTHON=... -P check_installed_module.cmake
file(REMOVE_RECURSE ${STAGE})
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DESTDIR ${CMAKE_COMMAND} --install ${BUILD} --prefix ${STAGE}
                RESULT_VARIABLE installed OUTPUT_QUIET)
if(NOT installed EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${STAGE} failed")
endif()
if(NOT EXISTS ${PACKAGES}/uavbench/__init__.py)
  message(FATAL_ERROR "no uavbench package in ${PACKAGES}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PACKAGES} PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c
          "import uavbench; assert uavbench.__file__.startswith('${PACKAGES}'), uavbench.__file__; env = uavbench.make('env2'); env.reset(seed=0); print(env.step([0.0])[1])"
  WORKING_DIRECTORY ${STAGE}  # not the build tree, which python3 -c would search first
  RESULT_VARIABLE imported OUTPUT_VARIABLE printed ERROR_VARIABLE errors)
if(NOT imported EQUAL 0)
  message(FATAL_ERROR "the installed module does not import: ${errors}")
endif()
message(STATUS "installed module steps: reward ${printed}")

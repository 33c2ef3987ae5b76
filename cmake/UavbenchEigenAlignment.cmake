# The alignment Eigen uses inside this build, for the installed package.
#
# Our own targets are compiled with -march=native, and Eigen's alignment of
# fixed-size members (and of the heap blocks it allocates) follows the
# vector width the flags allow: 64 bytes with AVX-512, 16 with plain
# x86-64. A project that links the installed libraries must lay out the
# same structs, but it should not have to take our CPU flags to do so. So
# the package passes on the two numbers the flags led to, as definitions
# (EIGEN_MAX_ALIGN_BYTES, EIGEN_MAX_STATIC_ALIGN_BYTES), and keeps
# -march=native to the targets of this tree.
#
# Sets UAVBENCH_EIGEN_MAX_ALIGN_BYTES and UAVBENCH_EIGEN_MAX_STATIC_ALIGN_BYTES.
function(uavbench_probe_eigen_alignment)
  set(flags "")
  if(UAVBENCH_NATIVE)
    set(flags -march=native)
  endif()
  try_run(run_result compile_result
    ${CMAKE_BINARY_DIR}/eigen_alignment_probe
    ${PROJECT_SOURCE_DIR}/cmake/eigen_alignment_probe.cpp
    COMPILE_DEFINITIONS ${flags}
    LINK_LIBRARIES Eigen3::Eigen
    CXX_STANDARD 20
    COMPILE_OUTPUT_VARIABLE compile_output
    RUN_OUTPUT_VARIABLE alignments)
  if(NOT compile_result OR NOT run_result EQUAL 0 OR NOT alignments MATCHES "^[0-9]+;[0-9]+$")
    message(FATAL_ERROR "uavbench: could not read Eigen's alignment for the installed package: ${compile_output}")
  endif()
  list(GET alignments 0 max_align)
  list(GET alignments 1 max_static_align)
  set(UAVBENCH_EIGEN_MAX_ALIGN_BYTES ${max_align} PARENT_SCOPE)
  set(UAVBENCH_EIGEN_MAX_STATIC_ALIGN_BYTES ${max_static_align} PARENT_SCOPE)
endfunction()

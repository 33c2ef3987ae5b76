uavbench_add_test(uavbench_core_tests
  SOURCES cell_files_test.cpp
  LIBS uavbench_core)

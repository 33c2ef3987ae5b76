uavbench_add_test(uavbench_core_tests
  SOURCES
    registry_test.cpp
  LIBS uavbench_core)

# The demonstration library's form on disk and its reader.
uavbench_add_test(uavbench_queries_tests
  SOURCES demonstration_library_test.cpp query_summary_test.cpp
  LIBS uavbench_queries uavbench_env uavbench_core)

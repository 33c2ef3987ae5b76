uavbench_add_test(uavbench_core_tests
  SOURCES cell_files_test.cpp cell_layout_test.cpp version_test.cpp registry_test.cpp file_batch_test.cpp
    yaml_reader_test.cpp csv_table_test.cpp output_directory_test.cpp wilson_interval_test.cpp
  LIBS uavbench_core)
target_compile_definitions(uavbench_core_tests PRIVATE UAVBENCH_PROJECT_VERSION="${PROJECT_VERSION}")

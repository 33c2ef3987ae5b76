uavbench_add_bench(uavbench_tracking_bench
  SOURCES path_tracker_bench.cpp
  LIBS uavbench_tracking)

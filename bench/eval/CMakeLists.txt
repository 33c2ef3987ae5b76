uavbench_add_bench(uavbench_eval_bench
  SOURCES path_tracker_bench.cpp
  LIBS uavbench_eval)

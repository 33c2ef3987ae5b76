# Time to first solution and to convergence of the OMPL planners on env2, env2b.
uavbench_add_bench(ompl_planners_bench SOURCES ompl_planners_bench.cpp LIBS uavbench_planners uavbench_env)

# The reference-optimum table (a plain program, not a Google Benchmark):
# scripts/nlopt-reference-results.sh runs it for results/planning/nlopt/.
add_executable(uavbench_nlopt_reference nlopt_reference_table.cpp)
target_link_libraries(uavbench_nlopt_reference PRIVATE uavbench_planners CLI11::CLI11)

uavbench_add_bench(uavbench_nlopt_bench SOURCES trajectory_optimizer_bench.cpp LIBS uavbench_planners)

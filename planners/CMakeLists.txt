add_library(uavbench_planners
  planner.cpp
  planner_registry.cpp
  # NLopt trajectory optimisation (direct shooting)
  torque_knots.cpp
  shooting_problem.cpp
  trajectory_optimizer.cpp)
target_include_directories(uavbench_planners PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(uavbench_planners PUBLIC uavbench_env)
# NLopt trajectory optimisation
find_package(NLopt REQUIRED)
target_link_libraries(uavbench_planners PRIVATE NLopt::nlopt)
